#pragma once
/// \file
/// `robosmc tune`'s records, DIR/tune.sqlite: every evaluation (its stage, its gains as text,
/// its score, its failed runs) and the search's fingerprint, so that --resume replays the
/// evaluations already done and refuses another search's database.

#include <sqlite3.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>

namespace robosmc::app {

class TuneRecords {
 public:
  /// Opens `path` (a fresh database unless `resume`). Throws ScenarioError when a resumed
  /// database has another fingerprint, std::runtime_error on a database error.
  TuneRecords(const std::string& path, const std::string& fingerprint, bool resume);
  TuneRecords(const TuneRecords&) = delete;
  TuneRecords& operator=(const TuneRecords&) = delete;

  /// An evaluation already done (by its gains' text): its score and failed runs; null if none.
  const std::pair<double, int>* find(const std::string& gains) const;
  void add(std::uint64_t evaluation, const std::string& stage, const std::string& gains,
           double score, int failed, std::uint64_t runs);
  std::size_t size() const { return done_.size(); }

 private:
  void exec(const std::string& sql);
  struct Close {
    void operator()(sqlite3* db) const { sqlite3_close(db); }
  };
  std::unique_ptr<sqlite3, Close> db_;
  std::map<std::string, std::pair<double, int>> done_;
};

}  // namespace robosmc::app
