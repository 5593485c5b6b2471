#include "app/bench/campaign_bench.hpp"

#include <sqlite3.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>

#include "app/campaign/run_campaign.hpp"
#include "app/output/table.hpp"
#include "app/papers/catalog.hpp"
#include "app/scenario/bundled_data.hpp"
#include "app/scenario/exit_status.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kSpeedupTarget = 1.85;
constexpr double kOwnCostTarget = 0.02;
constexpr double kMemoryTarget = 0.10;

std::string campaign_text(const std::string& scenario, std::uint64_t draws, double duration) {
  std::ostringstream s;
  s << "name: bench\nscenario: " << scenario << "\nseed: 3\ndraws: " << draws
    << "\nvary:\n  - key: duration\n    set: [" << duration
    << "]\n  - key: plant.masses\n    scale: {uniform: [0.8, 1.2]}\n    per_element: true\n";
  return s.str();
}

// The peak resident set [kB] since the last reset.
long peak_rss_kb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

bool reset_peak_rss() {
  return static_cast<bool>(std::ofstream("/proc/self/clear_refs") << "5");
}

// the sum of an execution's timings (scenario building and simulation of every run) [s]
double timed_seconds(const std::string& db) {
  sqlite3* h = nullptr;
  double sum = -1.0;
  sqlite3_stmt* q = nullptr;
  if (sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK &&
      sqlite3_prepare_v2(h, "SELECT SUM(seconds) FROM timings", -1, &q, nullptr) == SQLITE_OK &&
      sqlite3_step(q) == SQLITE_ROW)
    sum = sqlite3_column_double(q, 0);
  sqlite3_finalize(q);
  sqlite3_close(h);
  if (!(sum > 0.0)) throw std::runtime_error("cannot read the timings of " + db);
  return sum;
}

double campaign_seconds(const std::string& file, const std::string& out_dir, int jobs) {
  CampaignOptions o;
  o.file = file;
  o.out_dir = out_dir;
  o.jobs = jobs;
  o.quiet = true;
  std::ostringstream out, err;
  const auto start = Clock::now();
  if (run_campaign(registry(), o, out, err) != kExitOk)
    throw std::runtime_error("campaign failed: " + err.str());
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

int run_campaign_bench(bool quick, std::ostream& out, std::ostream& err, nlohmann::json& result) {
  const fs::path dir =
      fs::temp_directory_path() / ("robosmc_campaign_bench_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  try {
    const std::string scenario =
        bundled_path("scenarios/basics/planar2_noise_delay_disturbance.yaml");
    const std::uint64_t runs = quick ? 20 : 200;
    const std::string file = (dir / "speed.yaml").string();
    std::ofstream(file) << campaign_text(scenario, runs, 4.0);

    const double serial_s = campaign_seconds(file, (dir / "serial").string(), 1);
    const double parallel_s = campaign_seconds(file, (dir / "parallel").string(), 2);
    // the runs' own wall clock in the serial execution: building each scenario and simulating it
    const double runs_s = timed_seconds((dir / "serial" / "campaign.sqlite").string());
    const double speedup = serial_s / parallel_s, own = (serial_s - runs_s) / runs_s;

    // memory: the same short runs, 10 and 10^4 of them
    const std::uint64_t many = quick ? 200 : 10000;
    long small_kb = -1, large_kb = -1;
    for (std::uint64_t n : {std::uint64_t{10}, many}) {
      const std::string f = (dir / ("memory_" + std::to_string(n) + ".yaml")).string();
      std::ofstream(f) << campaign_text(scenario, n, 0.05);
      if (!reset_peak_rss())
        throw std::runtime_error("cannot reset the peak RSS (/proc/self/clear_refs)");
      campaign_seconds(f, (dir / ("memory_" + std::to_string(n))).string(), 2);
      (n == 10 ? small_kb : large_kb) = peak_rss_kb();
    }
    const double growth = static_cast<double>(large_kb - small_kb) / static_cast<double>(small_kb);

    result = {{"runs", runs},
              {"runs_own_s", runs_s},
              {"jobs1_s", serial_s},
              {"jobs2_s", parallel_s},
              {"speedup", speedup},
              {"speedup_target", kSpeedupTarget},
              {"own_cost_share", own},
              {"own_cost_target", kOwnCostTarget},
              {"peak_rss_kb", {{"10", small_kb}, {std::to_string(many), large_kb}}},
              {"peak_rss_growth", growth},
              {"peak_rss_target", kMemoryTarget},
              {"cores", std::thread::hardware_concurrency()}};
    out << "campaign (" << runs
        << " runs of planar2_noise_delay_disturbance, 2 controllers, 4 s):\n"
        << "  --jobs 1 " << format_fixed(serial_s, 2) << " s, --jobs 2 " << format_fixed(parallel_s, 2)
        << " s: speed-up " << format_fixed(speedup, 2) << " (target >= " << kSpeedupTarget << ": "
        << (speedup >= kSpeedupTarget ? "met" : "NOT met") << ")\n"
        << "  the runs' own time " << format_fixed(runs_s, 2) << " s of the --jobs 1 campaign's "
        << format_fixed(serial_s, 2) << " s: its own cost "
        << format_fixed(100.0 * own, 1) << " % (target <= " << 100.0 * kOwnCostTarget
        << " %: " << (own <= kOwnCostTarget ? "met" : "NOT met") << ")\n"
        << "  peak RSS: 10 runs " << format_fixed(static_cast<double>(small_kb) / 1024.0, 1) << " MB, "
        << many << " runs " << format_fixed(static_cast<double>(large_kb) / 1024.0, 1)
        << " MB: " << format_fixed(100.0 * growth, 1) << " % more (target <= " << 100.0 * kMemoryTarget
        << " %: " << (growth <= kMemoryTarget ? "met" : "NOT met") << ")\n";
  } catch (const std::exception& e) {
    fs::remove_all(dir);
    err << "robosmc bench --campaign: " << e.what() << '\n';
    return kExitFailure;
  }
  fs::remove_all(dir);
  return kExitOk;
}

}  // namespace robosmc::app
