// robosmc campaign under mpiexec (2 ranks) against the serial campaign in this process: the same
// records (digest) and the same summary.json, bit for bit; --resume under mpiexec runs exactly
// the missing runs; bad input exits 2 on every rank with one message. Built without ROBOSMC_MPI,
// its deliberate fallback: a launch by mpirun exits 2 with one message saying so.
#include "app/campaign/mpi_runner.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/papers/registry.hpp"
#include "app/scenario/exit_status.hpp"
#include "support/scratch_dir.hpp"
#include "tiny_campaign.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

// the tiny campaign, a little longer: 24 runs
const std::string kScenario = test_campaign::scenario("0.2");
const std::string kCampaign = test_campaign::campaign("tiny_mpi", 11, 12, "0.7");

struct Result {
  int status = -1;
  std::string out, err;
};

class MpiCampaign : public ::testing::Test {
 protected:
  test::ScratchDir dir{"mpi_campaign"};
  const std::string robosmc = std::string(ROBOSMC_BINARY_DIR) + "/app/robosmc";

  void SetUp() override {
    std::ofstream(dir / "tiny.yaml") << kScenario;
    std::ofstream(dir / "c.yaml") << kCampaign;
    // mpirun refuses root without these (containers, CI)
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
  }
  std::string path(const std::string& name) const { return (dir / name).string(); }

  // Runs `command` through the shell, stdout and stderr apart.
  Result shell(const std::string& command) const {
    const std::string o = path("stdout.txt"), e = path("stderr.txt");
    const int raw = std::system((command + " >'" + o + "' 2>'" + e + "'").c_str());
    Result r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = test::read_file(o);
    r.err = test::read_file(e);
    return r;
  }
  // `mpiexec -np ranks robosmc campaign ARGS`
  Result mpi(int ranks, const std::string& args) const {
#if defined(ROBOSMC_MPIEXEC)
    return shell(std::string("'") + ROBOSMC_MPIEXEC + "' -np " + std::to_string(ranks) +
                 " --oversubscribe --allow-run-as-root '" + robosmc + "' campaign " + args);
#else
    (void)ranks;
    (void)args;
    return {};
#endif
  }
  // the serial campaign, in this process (not under mpirun: MPI is never initialised)
  int serial(const std::string& out, const std::string& shard = "") {
    CampaignOptions o;
    o.file = path("c.yaml");
    o.out_dir = path(out);
    o.shard = shard;
    o.quiet = true;
    std::ostringstream sink, err;
    const int status = run_campaign(registry(), o, sink, err);
    EXPECT_EQ(status, kExitOk) << err.str();
    return status;
  }
  std::string digest(const std::string& out) const {
    return CampaignRecords(path(out) + "/campaign.sqlite", CampaignRecords::Mode::read).digest();
  }
  nlohmann::json summary(const std::string& out) const {
    return nlohmann::json::parse(test::read_file(dir / out / "summary.json"));
  }
};

#if defined(ROBOSMC_MPIEXEC)

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST_F(MpiCampaign, TwoRanksGiveTheSerialRecordsAndStatistics) {
  ASSERT_EQ(mpi_launch().size, 1);  // this process is not under mpirun
  serial("serial");
  const Result r = mpi(2, "'" + path("c.yaml") + "' --out '" + path("mpi") + "' --quiet");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(digest("mpi"), digest("serial"));
  EXPECT_EQ(summary("mpi"), summary("serial"));
  EXPECT_EQ(test::read_file(dir / "mpi" / "summary.json"),
            test::read_file(dir / "serial" / "summary.json"));  // byte for byte
  const CampaignRecords records(path("mpi") + "/campaign.sqlite", CampaignRecords::Mode::read);
  EXPECT_EQ(records.records(), 24u);
  EXPECT_EQ(records.controllers(), (std::vector<std::string>{"pd", "ct"}));
  // not a degenerate campaign: some runs fail the bound, the metrics differ between runs
  const std::vector<std::string> pd = records.statuses("pd");
  EXPECT_GT(std::count(pd.begin(), pd.end(), "ok"), 0);
  const std::vector<double> rms = records.metric("ct", "rms_norm", 0);
  EXPECT_NE(rms[0], rms[1]);

  // the tables on rank 0 only
  const Result loud = mpi(2, "'" + path("c.yaml") + "' --out '" + path("loud") + "'");
  ASSERT_EQ(loud.status, 0) << loud.out << loud.err;
  EXPECT_EQ(count(loud.out, "statistics in "), 1) << loud.out;
  EXPECT_EQ(digest("loud"), digest("serial"));
  // both ranks computed runs: "runs by rank: a on 0, b on 1" with a + b = 24, b > 0
  unsigned on0 = 0, on1 = 0;
  const auto at = loud.out.find("runs by rank: ");
  ASSERT_NE(at, std::string::npos) << loud.out;
  ASSERT_EQ(std::sscanf(loud.out.c_str() + at, "runs by rank: %u on 0, %u on 1", &on0, &on1), 2)
      << loud.out;
  EXPECT_EQ(on0 + on1, 24u);
  EXPECT_GT(on1, 0u);
}

TEST_F(MpiCampaign, ResumeUnderMpiexecRunsExactlyTheMissingRuns) {
  serial("serial");
  serial("part", "0/2");  // the even runs: a database with half the records
  ASSERT_EQ(digest("part") == digest("serial"), false);
  const Result r = mpi(2, "'" + path("c.yaml") + "' --out '" + path("part") + "' --resume --quiet");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(digest("part"), digest("serial"));
  EXPECT_EQ(summary("part"), summary("serial"));
  // three ranks on a resumed campaign with nothing left to do
  const Result again =
      mpi(3, "'" + path("c.yaml") + "' --out '" + path("part") + "' --resume --quiet");
  ASSERT_EQ(again.status, 0) << again.out << again.err;
  EXPECT_EQ(digest("part"), digest("serial"));
}

TEST_F(MpiCampaign, BadInputExitsTwoOnEveryRankWithOneMessage) {
  std::ofstream(dir / "bad.yaml") << "name: b\nscenario: tiny.yaml\ndraws: 0\n";
  const Result bad = mpi(2, "'" + path("bad.yaml") + "' --out '" + path("a") + "' --quiet");
  EXPECT_EQ(bad.status, kExitBadInput) << bad.out << bad.err;
  EXPECT_EQ(count(bad.err, "robosmc: "), 1) << bad.err;
  EXPECT_EQ(count(bad.err, "bad.yaml: line 3: draws: expected at least 1 draw"), 1) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "a"));

  const Result jobs = mpi(2, "'" + path("c.yaml") + "' --out '" + path("a") + "' --jobs 2");
  EXPECT_EQ(jobs.status, kExitBadInput) << jobs.out << jobs.err;
  EXPECT_EQ(count(jobs.err, "--jobs 2 with mpirun: each process runs one run at a time"), 1)
      << jobs.err;
  const Result only = mpi(2, "'" + path("c.yaml") + "' --out '" + path("a") + "' --only 3");
  EXPECT_EQ(only.status, kExitBadInput) << only.out << only.err;
  EXPECT_EQ(count(only.err, "--only re-runs one run: run it without mpirun"), 1) << only.err;
  const Result flag = mpi(2, "'" + path("c.yaml") + "' --out '" + path("a") + "' --frobnicate");
  EXPECT_EQ(flag.status, kExitBadInput) << flag.out << flag.err;
  EXPECT_EQ(count(flag.err, "--frobnicate"), 1) << flag.err;
  EXPECT_FALSE(fs::exists(dir / "a"));

  // the database: only rank 0 opens it, every rank exits 2
  serial("serial");
  const std::string before = digest("serial");
  const Result exists = mpi(2, "'" + path("c.yaml") + "' --out '" + path("serial") + "' --quiet");
  EXPECT_EQ(exists.status, kExitBadInput) << exists.out << exists.err;
  EXPECT_EQ(count(exists.err, "exists already"), 1) << exists.err;
  const Result nothing =
      mpi(2, "'" + path("c.yaml") + "' --out '" + path("none") + "' --resume --quiet");
  EXPECT_EQ(nothing.status, kExitBadInput) << nothing.out << nothing.err;
  EXPECT_EQ(count(nothing.err, "nothing to resume"), 1) << nothing.err;
  EXPECT_EQ(digest("serial"), before);
}

#else  // built without MPI: the deliberate fallback

TEST_F(MpiCampaign, WithoutMpiALaunchByMpirunExitsTwoSayingSo) {
  ASSERT_FALSE(mpi_backend_built());
  const std::string args =
      "'" + robosmc + "' campaign '" + path("c.yaml") + "' --out '" + path("a") + "' --quiet";
  const Result rank0 = shell("OMPI_COMM_WORLD_SIZE=2 OMPI_COMM_WORLD_RANK=0 " + args);
  EXPECT_EQ(rank0.status, kExitBadInput);
  EXPECT_NE(rank0.err.find("built without MPI (configure with -DROBOSMC_MPI=ON)"),
            std::string::npos)
      << rank0.err;
  const Result rank1 = shell("OMPI_COMM_WORLD_SIZE=2 OMPI_COMM_WORLD_RANK=1 " + args);
  EXPECT_EQ(rank1.status, kExitBadInput);
  EXPECT_EQ(rank1.err, "");  // rank 0 says it
  EXPECT_FALSE(fs::exists(dir / "a"));
}

#endif

}  // namespace
}  // namespace robosmc::app
