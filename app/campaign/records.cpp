#include "app/campaign/records.hpp"

#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>

#include "app/output/output_folder.hpp"

namespace robosmc::app {
namespace {

constexpr const char* kFormat = "robosmc-campaign-1";

const char* kSchema = R"sql(
CREATE TABLE campaign(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE runs(run INTEGER PRIMARY KEY, grid_point INTEGER NOT NULL, draw INTEGER NOT NULL,
                  seed INTEGER NOT NULL, status TEXT NOT NULL, message TEXT NOT NULL,
                  parameters TEXT NOT NULL);
CREATE TABLE dimensions(run INTEGER NOT NULL, dimension INTEGER NOT NULL, key TEXT NOT NULL,
                        label TEXT NOT NULL, value REAL, PRIMARY KEY(run, dimension)) WITHOUT ROWID;
CREATE TABLE results(run INTEGER NOT NULL, position INTEGER NOT NULL, controller TEXT NOT NULL,
                     status TEXT NOT NULL, message TEXT NOT NULL,
                     PRIMARY KEY(run, controller)) WITHOUT ROWID;
CREATE TABLE metrics(run INTEGER NOT NULL, controller TEXT NOT NULL, metric TEXT NOT NULL,
                     joint INTEGER NOT NULL, value REAL,
                     PRIMARY KEY(controller, metric, joint, run)) WITHOUT ROWID;
CREATE TABLE executions(execution TEXT PRIMARY KEY, started TEXT NOT NULL, host TEXT NOT NULL,
                        jobs INTEGER NOT NULL, git_commit TEXT NOT NULL);
CREATE TABLE timings(execution TEXT NOT NULL, run INTEGER NOT NULL, controller TEXT NOT NULL,
                     seconds REAL NOT NULL, PRIMARY KEY(execution, run, controller)) WITHOUT ROWID;
)sql";

std::string shortest_text(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

double nan() {
  return std::numeric_limits<double>::quiet_NaN();
}

// One prepared statement; binds by position from 1, steps, finalizes on destruction.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql, const std::string& path) : db_(db), path_(path) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) fail("prepare");
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, const std::string& v) {
    check(sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
    return *this;
  }
  Statement& bind(int i, std::int64_t v) {
    check(sqlite3_bind_int64(stmt_, i, v));
    return *this;
  }
  Statement& bind(int i, std::uint64_t v) { return bind(i, static_cast<std::int64_t>(v)); }
  Statement& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
  Statement& bind(int i, double v) {  // NaN as NULL (SQLite would store NULL anyway)
    check(std::isnan(v) ? sqlite3_bind_null(stmt_, i) : sqlite3_bind_double(stmt_, i, v));
    return *this;
  }
  /// One row read: true; done: false.
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    fail("step");
  }
  void run() {
    while (step()) {
    }
    sqlite3_reset(stmt_);
  }
  void reset() { sqlite3_reset(stmt_); }
  std::string text(int col) const {
    const auto* p = sqlite3_column_text(stmt_, col);
    return p ? std::string(reinterpret_cast<const char*>(p),
                           static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col)))
             : std::string();
  }
  int columns() const { return sqlite3_column_count(stmt_); }
  bool is_text(int col) const { return sqlite3_column_type(stmt_, col) == SQLITE_TEXT; }
  bool is_real(int col) const {
    const int t = sqlite3_column_type(stmt_, col);
    return t == SQLITE_FLOAT || t == SQLITE_NULL;
  }
  std::int64_t integer(int col) const { return sqlite3_column_int64(stmt_, col); }
  double real(int col) const {
    return sqlite3_column_type(stmt_, col) == SQLITE_NULL ? nan()
                                                          : sqlite3_column_double(stmt_, col);
  }

 private:
  void check(int rc) {
    if (rc != SQLITE_OK) fail("bind");
  }
  [[noreturn]] void fail(const char* what) {
    throw RecordsError(path_ + ": database " + what + " failed: " + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
  std::string path_;
};

void exec(sqlite3* db, const char* sql, const std::string& path) {
  char* message = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string m = message ? message : "unknown error";
    sqlite3_free(message);
    throw RecordsError(path + ": " + m);
  }
}

sqlite3* open_database(const std::string& path, int flags) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, flags | SQLITE_OPEN_FULLMUTEX, nullptr) != SQLITE_OK) {
    const std::string m = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    throw RecordsError(path + ": cannot open the database: " + m);
  }
  sqlite3_busy_timeout(db, 10000);
  // a bounded page cache (SQLite's default is 2 MiB): a run's write touches a few dozen pages and
  // the statistics read columns in key order, so a small cache costs no time, and memory stays
  // the same whatever the number of records
  try {
    exec(db, "PRAGMA cache_size=-512", path);
  } catch (...) {
    sqlite3_close(db);
    throw;
  }
  return db;
}

std::string hostname() {
  char buf[256] = {};
  gethostname(buf, sizeof buf - 1);
  return buf;
}

}  // namespace

// Delegates to the default constructor, so the object is whole before the body runs: a throw
// below (a refused --resume, a database of another format) runs the destructor, which closes the
// connection (LeakSanitizer found it left open, on Campaigns.BadInputExitsTwoAndWritesNothing).
CampaignRecords::CampaignRecords(const std::string& path, Mode mode, const Campaign* campaign)
    : CampaignRecords() {
  path_ = path;
  const bool exists = std::filesystem::exists(path);
  if (mode == Mode::create && exists)
    throw RecordsError(path +
                       ": exists already (resume it with --resume, or choose another --out)");
  if (mode != Mode::create && !exists) throw RecordsError(path + ": no campaign database here");
  const int flags =
      mode == Mode::read ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  db_ = open_database(path, flags);
  if (mode == Mode::read) {
    if (meta("format") != kFormat)
      throw RecordsError(path + ": not a robosmc campaign database (format '" + meta("format") +
                         "')");
    return;
  }
  // WAL: a commit is one append to the log, and a killed process leaves the last whole
  // transaction; NORMAL sync is safe against a killed process (only power loss may drop the
  // last commits, never corrupt them)
  exec(db_, "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;", path_);
  if (mode == Mode::create) {
    exec(db_, "BEGIN", path_);
    exec(db_, kSchema, path_);
    Statement put(db_, "INSERT INTO campaign(key, value) VALUES(?, ?)", path_);
    const std::pair<const char*, std::string> rows[] = {
        {"format", kFormat},
        {"name", campaign->name},
        {"file", campaign->file},
        {"text", campaign->text},
        {"sha256", campaign->sha256},
        {"scenario_file", campaign->scenario_file},
        {"scenario_text", campaign->scenario_text},
        {"runs", std::to_string(campaign->runs())},
        {"draws", std::to_string(campaign->draws)},
        {"controllers", ""},
        {"error_bound", shortest_text(campaign->error_bound)},
        {"bootstrap_resamples", std::to_string(campaign->bootstrap_resamples)},
        {"confidence_level", shortest_text(campaign->confidence_level)}};
    for (const auto& [k, v] : rows) put.bind(1, std::string(k)).bind(2, v).run();
    exec(db_, "COMMIT", path_);
    return;
  }
  // resume: the same campaign file and the same run count (--draws)
  if (meta("format") != kFormat) throw RecordsError(path + ": not a robosmc campaign database");
  if (meta("sha256") != campaign->sha256)
    throw RecordsError(path + ": the database is of another campaign file (sha256 " +
                       meta("sha256").substr(0, 12) + "…, this file's " +
                       campaign->sha256.substr(0, 12) + "…)");
  if (meta("runs") != std::to_string(campaign->runs()))
    throw RecordsError(path + ": the database plans " + meta("runs") + " runs, this campaign " +
                       std::to_string(campaign->runs()) + " (--draws differs)");
}

CampaignRecords CampaignRecords::copy_campaign(const std::string& path,
                                               const CampaignRecords& like) {
  if (std::filesystem::exists(path)) throw RecordsError(path + ": exists already");
  CampaignRecords out;
  out.path_ = path;
  out.db_ = open_database(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  exec(out.db_, "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;", path);
  exec(out.db_, "BEGIN", path);
  exec(out.db_, kSchema, path);
  Statement get(like.db_, "SELECT key, value FROM campaign ORDER BY key", like.path_);
  Statement put(out.db_, "INSERT INTO campaign(key, value) VALUES(?, ?)", path);
  while (get.step()) put.bind(1, get.text(0)).bind(2, get.text(1)).run();
  exec(out.db_, "COMMIT", path);
  return out;
}

CampaignRecords::~CampaignRecords() {
  sqlite3_close(db_);
}
CampaignRecords::CampaignRecords(CampaignRecords&& o) noexcept
    : db_(std::exchange(o.db_, nullptr)), path_(std::move(o.path_)) {}
CampaignRecords& CampaignRecords::operator=(CampaignRecords&& o) noexcept {
  std::swap(db_, o.db_);
  std::swap(path_, o.path_);
  return *this;
}

std::string CampaignRecords::begin_execution(int jobs) {
  const auto now = std::chrono::system_clock::now();
  const std::string started = std::to_string(
      std::chrono::duration_cast<std::chrono::microseconds>(now.time_since_epoch()).count());
  const std::string id = started + "-" + std::to_string(getpid());
  Statement(db_, "INSERT INTO executions VALUES(?, ?, ?, ?, ?)", path_)
      .bind(1, id)
      .bind(2, started)
      .bind(3, hostname())
      .bind(4, jobs)
      .bind(5, std::string(git_commit()))
      .run();
  return id;
}

void CampaignRecords::write(const RunRecord& r, const std::string& execution) {
  exec(db_, "BEGIN IMMEDIATE", path_);
  try {
    Statement(db_, "INSERT INTO runs VALUES(?, ?, ?, ?, ?, ?, ?)", path_)
        .bind(1, r.run)
        .bind(2, r.grid_point)
        .bind(3, r.draw)
        .bind(4, r.seed)
        .bind(5, r.status)
        .bind(6, r.message)
        .bind(7, r.parameters)
        .run();
    Statement dim(db_, "INSERT INTO dimensions VALUES(?, ?, ?, ?, ?)", path_);
    for (std::size_t j = 0; j < r.dimensions.size(); ++j)
      dim.bind(1, r.run)
          .bind(2, static_cast<int>(j))
          .bind(3, r.dimensions[j].key)
          .bind(4, r.dimensions[j].label)
          .bind(5, r.dimensions[j].value)
          .run();
    Statement result(db_, "INSERT INTO results VALUES(?, ?, ?, ?, ?)", path_);
    Statement metric(db_, "INSERT INTO metrics VALUES(?, ?, ?, ?, ?)", path_);
    Statement timing(db_, "INSERT INTO timings VALUES(?, ?, ?, ?)", path_);
    for (std::size_t c = 0; c < r.controllers.size(); ++c) {
      const ControllerRecord& cr = r.controllers[c];
      result.bind(1, r.run)
          .bind(2, static_cast<int>(c))
          .bind(3, cr.controller)
          .bind(4, cr.status)
          .bind(5, cr.message)
          .run();
      for (const MetricValue& m : cr.metrics)
        metric.bind(1, r.run)
            .bind(2, cr.controller)
            .bind(3, m.metric)
            .bind(4, m.joint)
            .bind(5, m.value)
            .run();
      if (!execution.empty())
        timing.bind(1, execution).bind(2, r.run).bind(3, cr.controller).bind(4, cr.seconds).run();
    }
    if (!execution.empty())
      timing.bind(1, execution).bind(2, r.run).bind(3, std::string("(load)")).bind(4, r.load_seconds).run();
    // the controllers, in the campaign's order, known from the first record with any
    if (!r.controllers.empty() && meta("controllers").empty()) {
      std::string names;
      for (const ControllerRecord& cr : r.controllers)
        names += (names.empty() ? "" : "\n") + cr.controller;
      Statement(db_, "UPDATE campaign SET value = ? WHERE key = 'controllers'", path_)
          .bind(1, names)
          .run();
    }
    exec(db_, "COMMIT", path_);
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

std::string CampaignRecords::meta(const std::string& key) const {
  sqlite3_stmt* probe = nullptr;  // a database without the table is not a campaign's
  if (sqlite3_prepare_v2(db_, "SELECT value FROM campaign WHERE key = ?", -1, &probe, nullptr) !=
      SQLITE_OK)
    return {};
  sqlite3_finalize(probe);
  Statement s(db_, "SELECT value FROM campaign WHERE key = ?", path_);
  s.bind(1, key);
  return s.step() ? s.text(0) : std::string();
}

std::uint64_t CampaignRecords::planned_runs() const {
  return std::stoull(meta("runs"));
}

std::vector<bool> CampaignRecords::done() const {
  std::vector<bool> out(planned_runs(), false);
  Statement s(db_, "SELECT run FROM runs", path_);
  while (s.step()) {
    const auto i = static_cast<std::uint64_t>(s.integer(0));
    if (i < out.size()) out[i] = true;
  }
  return out;
}

std::uint64_t CampaignRecords::records() const {
  Statement s(db_, "SELECT COUNT(*) FROM runs", path_);
  s.step();
  return static_cast<std::uint64_t>(s.integer(0));
}

std::vector<std::string> CampaignRecords::controllers() const {
  std::vector<std::string> out;
  const std::string names = meta("controllers");
  std::size_t start = 0;
  while (start < names.size()) {
    const std::size_t end = std::min(names.find('\n', start), names.size());
    out.push_back(names.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

std::vector<std::uint64_t> CampaignRecords::run_indices() const {
  std::vector<std::uint64_t> out;
  Statement s(db_, "SELECT run FROM runs ORDER BY run", path_);
  while (s.step()) out.push_back(static_cast<std::uint64_t>(s.integer(0)));
  return out;
}

std::vector<double> CampaignRecords::metric(const std::string& controller, const std::string& name,
                                            int joint) const {
  std::vector<double> out;
  Statement s(db_,
              "SELECT m.value FROM runs r LEFT JOIN metrics m ON m.run = r.run AND "
              "m.controller = ? AND m.metric = ? AND m.joint = ? ORDER BY r.run",
              path_);
  s.bind(1, controller).bind(2, name).bind(3, joint);
  while (s.step()) out.push_back(s.real(0));
  return out;
}

std::vector<std::pair<std::string, std::vector<int>>> CampaignRecords::metric_names() const {
  std::vector<std::pair<std::string, std::vector<int>>> out;
  Statement s(db_, "SELECT DISTINCT metric, joint FROM metrics ORDER BY metric, joint", path_);
  while (s.step()) {
    if (out.empty() || out.back().first != s.text(0))
      out.emplace_back(s.text(0), std::vector<int>{});
    out.back().second.push_back(static_cast<int>(s.integer(1)));
  }
  return out;
}

std::vector<std::string> CampaignRecords::statuses(const std::string& controller) const {
  std::vector<std::string> out;
  Statement s(db_,
              "SELECT r.status, x.status FROM runs r LEFT JOIN results x ON x.run = r.run AND "
              "x.controller = ? ORDER BY r.run",
              path_);
  s.bind(1, controller);
  while (s.step()) out.push_back(s.text(0) == "ok" ? s.text(1) : s.text(0));
  return out;
}

std::vector<std::string> CampaignRecords::dimension_keys() const {
  std::vector<std::string> out;
  Statement s(db_,
              "SELECT dimension, key FROM dimensions WHERE run = (SELECT MIN(run) FROM runs) "
              "ORDER BY dimension",
              path_);
  while (s.step()) out.push_back(s.text(1));
  return out;
}

bool DimensionColumn::labelled() const {
  return !label.empty() && std::find(label.begin(), label.end(), kNoLabel) == label.end();
}

DimensionColumn CampaignRecords::dimension_column(int dimension) const {
  DimensionColumn out;
  std::map<std::string, std::uint32_t> index;
  Statement s(db_,
              "SELECT d.label, d.value FROM runs r LEFT JOIN dimensions d ON d.run = r.run "
              "AND d.dimension = ? ORDER BY r.run",
              path_);
  s.bind(1, dimension);
  while (s.step()) {
    const std::string label = s.text(0);
    std::uint32_t at = DimensionColumn::kNoLabel;
    if (!label.empty()) {
      const auto [it, fresh] = index.try_emplace(label, static_cast<std::uint32_t>(out.labels.size()));
      if (fresh) out.labels.push_back(label);
      at = it->second;
    }
    out.label.push_back(at);
    out.value.push_back(s.real(1));
  }
  return out;
}

std::optional<RunRecord> CampaignRecords::record(std::uint64_t run) const {
  Statement s(db_,
              "SELECT grid_point, draw, seed, status, message, parameters FROM runs WHERE run = ?",
              path_);
  s.bind(1, run);
  if (!s.step()) return std::nullopt;
  RunRecord r;
  r.run = run;
  r.grid_point = static_cast<std::uint64_t>(s.integer(0));
  r.draw = static_cast<std::uint64_t>(s.integer(1));
  r.seed = static_cast<std::uint64_t>(s.integer(2));
  r.status = s.text(3);
  r.message = s.text(4);
  r.parameters = s.text(5);
  Statement d(db_, "SELECT key, label, value FROM dimensions WHERE run = ? ORDER BY dimension",
              path_);
  d.bind(1, run);
  while (d.step()) r.dimensions.push_back({d.text(0), d.text(1), d.real(2)});
  Statement c(db_,
              "SELECT controller, status, message FROM results WHERE run = ? ORDER BY position",
              path_);
  c.bind(1, run);
  while (c.step()) r.controllers.push_back({c.text(0), c.text(1), c.text(2), {}, 0.0});
  Statement m(db_,
              "SELECT metric, joint, value FROM metrics WHERE run = ? AND controller = ? "
              "ORDER BY metric, joint",
              path_);
  for (ControllerRecord& cr : r.controllers) {
    m.bind(1, run).bind(2, cr.controller);
    while (m.step()) cr.metrics.push_back({m.text(0), static_cast<int>(m.integer(1)), m.real(2)});
    m.reset();
  }
  return r;
}

std::string CampaignRecords::digest() const {
  // every record column in a fixed order, each table's primary-key order (so no query needs a
  // sorter's memory): text as text, numbers by their bits, hashed as it is read (never the whole
  // database in memory)
  Sha256 hash;
  std::string bytes;
  const char* queries[] = {
      "SELECT run, grid_point, draw, seed, status, message, parameters FROM runs ORDER BY run",
      "SELECT run, dimension, key, label, value FROM dimensions ORDER BY run, dimension",
      "SELECT run, position, controller, status, message FROM results ORDER BY run, controller",
      ("SELECT run, controller, metric, joint, value FROM metrics "
       "ORDER BY controller, metric, joint, run")};
  for (const char* q : queries) {
    Statement s(db_, q, path_);
    while (s.step()) {
      for (int col = 0; col < s.columns(); ++col) {
        bytes += '\x1f';
        if (s.is_text(col)) {
          bytes += s.text(col);
        } else if (s.is_real(col)) {
          const double v = s.real(col);
          bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
        } else {
          const std::int64_t v = s.integer(col);
          bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
        }
      }
      bytes += '\x1e';
      if (bytes.size() > 65536) {
        hash.add(bytes);
        bytes.clear();
      }
    }
  }
  hash.add(bytes);
  return hash.hex();
}

std::uint64_t CampaignRecords::merge_from(const CampaignRecords& shard) {
  if (shard.meta("sha256") != meta("sha256") || shard.meta("runs") != meta("runs"))
    throw RecordsError(shard.path_ + ": a shard of another campaign (or another --draws) than " +
                       path_);
  std::uint64_t added = 0;
  std::vector<bool> have = done();
  for (std::uint64_t run : shard.run_indices()) {
    std::optional<RunRecord> r = shard.record(run);
    if (have[run]) {
      if (record(run)->parameters != r->parameters)
        throw RecordsError(shard.path_ + ": run " + std::to_string(run) + " differs from " + path_);
      continue;
    }
    write(*r, "");
    have[run] = true;
    ++added;
  }
  return added;
}

}  // namespace robosmc::app
