#include "app/tune/tune_records.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "app/scenario/yaml_node.hpp"

namespace robosmc::app {
namespace {

std::string column_text(sqlite3_stmt* s, int i) {
  const unsigned char* t = sqlite3_column_text(s, i);
  return t ? reinterpret_cast<const char*>(t) : "";
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

// every row of `sql`, handed to `row`
template <typename F>
void for_each_row(sqlite3* db, const std::string& sql, F&& row) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) != SQLITE_OK)
    throw std::runtime_error(std::string("tune.sqlite: ") + sqlite3_errmsg(db));
  while (sqlite3_step(s) == SQLITE_ROW) row(s);
  sqlite3_finalize(s);
}

}  // namespace

TuneRecords::TuneRecords(const std::string& path, const std::string& fingerprint, bool resume) {
  if (!resume) std::filesystem::remove(path);
  sqlite3* db = nullptr;
  const int opened = sqlite3_open(path.c_str(), &db);
  db_.reset(db);  // closed by its deleter on every path, a throw below included
  if (opened != SQLITE_OK)
    throw std::runtime_error(path + ": cannot open: " + sqlite3_errmsg(db));
  exec("CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT);"
       "CREATE TABLE IF NOT EXISTS evaluations(evaluation INTEGER PRIMARY KEY, stage TEXT, "
       "gains TEXT, score REAL, failed INTEGER, runs INTEGER);");
  std::string stored;
  for_each_row(db_.get(), "SELECT value FROM meta WHERE key = 'fingerprint'",
               [&stored](sqlite3_stmt* s) { stored = column_text(s, 0); });
  if (stored.empty()) {
    exec("INSERT INTO meta VALUES('fingerprint', " + quoted(fingerprint) + ")");
  } else if (stored != fingerprint) {
    throw ScenarioError(path + ": --resume: this database is of another search (scenario, "
                               "controller, budget, objective or seed differ)");
  }
  for_each_row(db_.get(), "SELECT gains, score, failed FROM evaluations ORDER BY evaluation",
               [this](sqlite3_stmt* s) {
                 done_[column_text(s, 0)] = {sqlite3_column_double(s, 1),
                                             sqlite3_column_int(s, 2)};
               });
}

const std::pair<double, int>* TuneRecords::find(const std::string& gains) const {
  const auto it = done_.find(gains);
  return it == done_.end() ? nullptr : &it->second;
}

void TuneRecords::add(std::uint64_t evaluation, const std::string& stage,
                      const std::string& gains, double score, int failed, std::uint64_t runs) {
  char number[32];
  std::snprintf(number, sizeof number, "%.17g", score);
  exec("INSERT OR REPLACE INTO evaluations VALUES(" + std::to_string(evaluation) + ", " +
       quoted(stage) + ", " + quoted(gains) + ", " + number + ", " + std::to_string(failed) +
       ", " + std::to_string(runs) + ")");
  done_[gains] = {score, failed};
}

void TuneRecords::exec(const std::string& sql) {
  char* msg = nullptr;
  if (sqlite3_exec(db_.get(), sql.c_str(), nullptr, nullptr, &msg) != SQLITE_OK) {
    const std::string m = msg ? msg : "?";
    sqlite3_free(msg);
    throw std::runtime_error("tune.sqlite: " + m);
  }
}

}  // namespace robosmc::app
