// robosmc campaign end to end: serial = parallel = merged shards, bit for bit; a campaign killed
// with SIGKILL leaves whole records and resumes to the records and statistics of an
// uninterrupted one; --only reproduces a run's record; bad input writes nothing.
#include "app/campaign/run_campaign.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "app/papers/registry.hpp"
#include "app/scenario/exit_status.hpp"
#include "support/scratch_dir.hpp"
#include "tiny_campaign.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

const std::string kScenario = test_campaign::scenario("0.08");

std::string campaign_text(int draws) {
  return test_campaign::campaign("tiny_campaign", 5, draws, "0.5");
}

class Campaigns : public ::testing::Test {
 protected:
  test::ScratchDir dir{"campaign"};
  std::ostringstream out_, err_;

  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
  void SetUp() override { write("tiny.yaml", kScenario); }
  int run(CampaignOptions o) {
    o.quiet = true;
    out_.str("");
    err_.str("");
    return run_campaign(registry(), o, out_, err_);
  }
  CampaignOptions options(const std::string& file, const std::string& out, int jobs = 1) {
    CampaignOptions o;
    o.file = file;
    o.out_dir = (dir / out).string();
    o.jobs = jobs;
    return o;
  }
  std::string digest(const std::string& out) {
    return CampaignRecords((dir / out / "campaign.sqlite").string(), CampaignRecords::Mode::read)
        .digest();
  }
  nlohmann::json summary(const std::string& out) {
    return nlohmann::json::parse(test::read_file(dir / out / "summary.json"));
  }
};

TEST_F(Campaigns, SerialParallelAndMergedShardsGiveTheSameRecords) {
  const std::string file = write("c.yaml", campaign_text(8));  // 16 runs
  ASSERT_EQ(run(options(file, "serial", 1)), kExitOk) << err_.str();
  ASSERT_EQ(run(options(file, "two", 2)), kExitOk) << err_.str();
  ASSERT_EQ(run(options(file, "four", 4)), kExitOk) << err_.str();
  CampaignOptions a = options(file, "shard0", 2), b = options(file, "shard1", 1);
  a.shard = "0/2";
  b.shard = "1/2";
  ASSERT_EQ(run(a), kExitOk) << err_.str();
  ASSERT_EQ(run(b), kExitOk) << err_.str();
  EXPECT_EQ(summary("shard0")["campaign"]["records"], 8);
  ASSERT_EQ(
      merge_campaign((dir / "merged").string(),
                     {(dir / "shard0").string(), (dir / "shard1").string()}, true, out_, err_),
      kExitOk)
      << err_.str();

  const std::string serial = digest("serial");
  EXPECT_EQ(summary("serial")["campaign"]["records"], 16);
  EXPECT_EQ(digest("two"), serial);
  EXPECT_EQ(digest("four"), serial);
  EXPECT_EQ(digest("merged"), serial);
  EXPECT_NE(digest("shard0"), serial);  // the digest does see a difference
  // and so the statistics, bit for bit
  EXPECT_EQ(summary("two"), summary("serial"));
  EXPECT_EQ(summary("merged")["controllers"], summary("serial")["controllers"]);
  EXPECT_EQ(summary("merged")["comparisons"], summary("serial")["comparisons"]);
  // the records are real runs: finite metrics that differ between runs
  const CampaignRecords r((dir / "serial" / "campaign.sqlite").string(),
                          CampaignRecords::Mode::read);
  const std::vector<double> rms = r.metric("pd", "rms_norm", 0);
  ASSERT_EQ(rms.size(), 16u);
  for (double v : rms) EXPECT_TRUE(std::isfinite(v) && v > 0.0);
  EXPECT_NE(rms[0], rms[1]);
  EXPECT_EQ(r.controllers(), (std::vector<std::string>{"pd", "ct"}));
}

TEST_F(Campaigns, OnlyReRunsOneRunIntoAFullFolderAndMatchesItsRecord) {
  const std::string file = write("c.yaml", campaign_text(4));
  ASSERT_EQ(run(options(file, "out", 2)), kExitOk) << err_.str();
  CampaignOptions o = options(file, "out");
  o.only = 5;
  o.quiet = false;
  out_.str("");
  ASSERT_EQ(run_campaign(registry(), o, out_, err_), kExitOk) << err_.str();
  EXPECT_NE(out_.str().find("run 5: the same metrics as its record, bit for bit"),
            std::string::npos)
      << out_.str();
  const fs::path folder = dir / "out" / "runs" / "5";
  EXPECT_TRUE(fs::exists(folder / "pd.csv.zst"));
  EXPECT_TRUE(fs::exists(folder / "ct.csv.zst"));
  const auto s = nlohmann::json::parse(test::read_file(folder / "summary.json"));
  EXPECT_EQ(s["campaign"]["run"], 5);
  // the folder's scenario.yaml is the run's edited scenario: its seed is the run's
  EXPECT_NE(test::read_file(folder / "scenario.yaml")
                .find("seed: " + std::to_string(s["campaign"]["seed"].get<std::uint64_t>())),
            std::string::npos);
  const CampaignRecords r((dir / "out" / "campaign.sqlite").string(), CampaignRecords::Mode::read);
  EXPECT_EQ(s["runs"][0]["metrics"]["rms_norm"].get<double>(), r.metric("pd", "rms_norm", 0)[5]);
}

TEST_F(Campaigns, BadInputExitsTwoAndWritesNothing) {
  const std::string file = write("c.yaml", campaign_text(2));
  CampaignOptions shard = options(file, "a");
  shard.shard = "3/2";
  EXPECT_EQ(run(shard), kExitBadInput);
  EXPECT_NE(err_.str().find("--shard 3/2: expected 0 <= i < N"), std::string::npos) << err_.str();
  CampaignOptions only = options(file, "a");
  only.only = 4;
  EXPECT_EQ(run(only), kExitBadInput);
  EXPECT_NE(err_.str().find("runs 0 to 3"), std::string::npos) << err_.str();
  const std::string bad = write("bad.yaml", "name: b\nscenario: tiny.yaml\ndraws: 0\n");
  EXPECT_EQ(run(options(bad, "a")), kExitBadInput);
  EXPECT_NE(err_.str().find("bad.yaml: line 3: draws: expected at least 1 draw"), std::string::npos)
      << err_.str();
  EXPECT_FALSE(fs::exists(dir / "a"));  // nothing written

  // an existing database is never overwritten, and resumed only by its own campaign
  ASSERT_EQ(run(options(file, "out")), kExitOk) << err_.str();
  const std::string before = digest("out");
  EXPECT_EQ(run(options(file, "out")), kExitBadInput);
  EXPECT_NE(err_.str().find("exists already"), std::string::npos) << err_.str();
  const std::string other = write("other.yaml", campaign_text(2) + "# another campaign\n");
  CampaignOptions resume = options(other, "out");
  resume.resume = true;
  EXPECT_EQ(run(resume), kExitBadInput);
  EXPECT_NE(err_.str().find("another campaign file (sha256"), std::string::npos) << err_.str();
  CampaignOptions more = options(file, "out");
  more.resume = true;
  more.draws = 3;
  EXPECT_EQ(run(more), kExitBadInput);
  EXPECT_NE(err_.str().find("--draws differs"), std::string::npos) << err_.str();
  EXPECT_EQ(digest("out"), before);
}

TEST_F(Campaigns, OutputFoldersFollowTheFolderRules) {
  const std::string file = write("c.yaml", campaign_text(2));
  // a fresh campaign starts in a new or an empty folder, not among someone's files
  fs::create_directory(dir / "mine");
  std::ofstream(dir / "mine" / "notes.txt") << "keep me\n";
  EXPECT_EQ(run(options(file, "mine")), kExitBadInput);
  EXPECT_NE(err_.str().find("mine: is not empty; a campaign starts in a new or an empty folder"),
            std::string::npos)
      << err_.str();
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "mine"), {}), 1);
  fs::create_directory(dir / "empty");
  ASSERT_EQ(run(options(file, "empty")), kExitOk) << err_.str();
  EXPECT_TRUE(fs::exists(dir / "empty" / ".robosmc"));
  // --only I replaces DIR/runs/I/ whole, and is refused in someone's folder
  CampaignOptions only = options(file, "empty");
  only.only = 1;
  ASSERT_EQ(run(only), kExitOk) << err_.str();
  std::ofstream(dir / "empty" / "runs" / "1" / "stale.csv") << "from before\n";
  ASSERT_EQ(run(only), kExitOk) << err_.str();
  EXPECT_FALSE(fs::exists(dir / "empty" / "runs" / "1" / "stale.csv"));
  EXPECT_TRUE(fs::exists(dir / "empty" / "runs" / "1" / "summary.json"));
  only.out_dir = (dir / "mine").string();
  EXPECT_EQ(run(only), kExitBadInput);
  EXPECT_NE(err_.str().find("mine: is not empty and was not written by robosmc"),
            std::string::npos)
      << err_.str();
  EXPECT_FALSE(fs::exists(dir / "mine" / "runs"));
}

// Every run in the database has all its rows: a result per controller, the same number of
// metric rows for each.
void expect_whole_records(const std::string& db) {
  sqlite3* h = nullptr;
  ASSERT_EQ(sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  auto scalar = [h](const char* sql) {
    sqlite3_stmt* s = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(h, sql, -1, &s, nullptr), SQLITE_OK) << sql;
    EXPECT_EQ(sqlite3_step(s), SQLITE_ROW);
    const long long v = sqlite3_column_int64(s, 0);
    sqlite3_finalize(s);
    return v;
  };
  {
    sqlite3_stmt* s = nullptr;
    ASSERT_EQ(sqlite3_prepare_v2(h, "PRAGMA integrity_check", -1, &s, nullptr), SQLITE_OK);
    ASSERT_EQ(sqlite3_step(s), SQLITE_ROW);
    EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(s, 0)), "ok");
    sqlite3_finalize(s);
  }
  const long long runs = scalar("SELECT COUNT(*) FROM runs");
  EXPECT_EQ(scalar("SELECT COUNT(*) FROM results"), 2 * runs);
  EXPECT_EQ(scalar("SELECT COUNT(DISTINCT run) FROM metrics"), runs);
  EXPECT_EQ(
      scalar("SELECT COUNT(*) FROM (SELECT run, controller, COUNT(*) AS n FROM metrics GROUP BY "
             "run, controller) WHERE n <> (SELECT COUNT(*) FROM metrics WHERE run = "
             "(SELECT MIN(run) FROM runs) AND controller = 'pd')"),
      0);
  sqlite3_close(h);
}

long long records_in(const std::string& db) {
  sqlite3* h = nullptr;
  if (sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(h);
    return 0;
  }
  sqlite3_stmt* s = nullptr;
  long long n = 0;
  if (sqlite3_prepare_v2(h, "SELECT COUNT(*) FROM runs", -1, &s, nullptr) == SQLITE_OK &&
      sqlite3_step(s) == SQLITE_ROW)
    n = sqlite3_column_int64(s, 0);
  sqlite3_finalize(s);
  sqlite3_close(h);
  return n;
}

// Starts `robosmc campaign … --quiet`, waits until the database holds at least `records` runs,
// then SIGKILLs it. Returns the records at the kill (the process must not have finished).
long long start_and_kill(const std::vector<std::string>& args, const std::string& db,
                         long long records) {
  const std::string exe = std::string(ROBOSMC_BINARY_DIR) + "/app/robosmc";
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv{const_cast<char*>(exe.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  long long seen = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (fs::exists(db) && (seen = records_in(db)) >= records) break;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return -1;  // finished before the kill
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  return seen;
}

TEST_F(Campaigns, KilledTwiceAndResumedEqualsUninterrupted) {
  const int draws = 150;  // 300 runs
  const std::string file = write("c.yaml", campaign_text(draws));
  const std::string killed = (dir / "killed").string(), db = killed + "/campaign.sqlite";
  const long long first =
      start_and_kill({"campaign", file, "--out", killed, "--jobs", "2", "--quiet"}, db, 10);
  ASSERT_GE(first, 10) << "the campaign ended before it could be killed";
  ASSERT_LT(records_in(db), 2 * draws);
  expect_whole_records(db);
  const long long second = start_and_kill(
      {"campaign", file, "--out", killed, "--resume", "--quiet"}, db, records_in(db) + 40);
  ASSERT_GE(second, first + 40);
  ASSERT_LT(records_in(db), 2 * draws);
  expect_whole_records(db);

  CampaignOptions resume = options(file, "killed", 2);
  resume.resume = true;
  ASSERT_EQ(run(resume), kExitOk) << err_.str();
  ASSERT_EQ(run(options(file, "whole", 2)), kExitOk) << err_.str();
  EXPECT_EQ(digest("killed"), digest("whole"));
  EXPECT_EQ(summary("killed"), summary("whole"));
  EXPECT_EQ(summary("killed")["campaign"]["records"], 2 * draws);
  // three executions wrote the killed campaign's records
  const CampaignRecords r(db, CampaignRecords::Mode::read);
  EXPECT_EQ(r.records(), static_cast<std::uint64_t>(2 * draws));
}

TEST_F(Campaigns, FaultsAreADimensionAndTheControllersStayFinite) {
  const std::string file = write("faults.yaml", R"(name: faults
scenario: tiny.yaml
draws: 3
vary:
  - key: faults
    set:
      - []
      - [{kind: sensor_value, value: .nan, start: 0.01, duration: .inf, probability: 0.2}]
      - [{kind: sensor_hold, start: 0.0, duration: .inf, probability: 0.3}]
    labels: [none, nan, hold]
)");
  ASSERT_EQ(run(options(file, "out")), kExitOk) << err_.str();
  const CampaignRecords r((dir / "out" / "campaign.sqlite").string(), CampaignRecords::Mode::read);
  const std::vector<double> injected = r.metric("pd", "faults_injected", 0);
  const std::vector<double> held = r.metric("pd", "input_not_finite", 0);
  ASSERT_EQ(injected.size(), 9u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(injected[i], 0.0);
  for (int i = 3; i < 9; ++i) EXPECT_GT(injected[i], 0.0);
  for (int i = 3; i < 6; ++i) EXPECT_GT(held[i], 0.0);  // NaN readings held by the controller
  for (const char* c : {"pd", "ct"})
    for (const std::string& s : r.statuses(c)) EXPECT_EQ(s, "ok") << c;
  const auto dims = summary("out")["by_dimension"];
  ASSERT_EQ(dims.size(), 1u);
  EXPECT_EQ(dims[0]["values"][1]["label"], "nan");
  EXPECT_EQ(dims[0]["values"][1]["runs"], 3);
}

}  // namespace
}  // namespace robosmc::app
