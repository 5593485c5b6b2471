#include "app/bench/instruction_bench.hpp"

#include <spawn.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/bench/update_cases.hpp"
#include "app/output/output_folder.hpp"
#include "app/output/table.hpp"
#include "app/scenario/exit_status.hpp"

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define ROBOSMC_HAVE_CALLGRIND 1
#else
#define ROBOSMC_HAVE_CALLGRIND 0
#endif

extern char** environ;

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kDirVariable = "ROBOSMC_CALLGRIND_DIR";  // set for the child under valgrind
constexpr double kWorstOverMedianTarget = 3.0;
constexpr double kDisturbance = 0.2;  // [rad] measurement offset in the disturbed phase

enum class Phase { tracking, disturbed, recovering };

const char* to_string(Phase p) {
  return p == Phase::tracking ? "tracking" : p == Phase::disturbed ? "disturbed" : "recovering";
}

// samples [0.4 K, 0.5 K) are disturbed
Phase phase_of(int k, int calls) {
  if (10 * k < 4 * calls) return Phase::tracking;
  return 10 * k < 5 * calls ? Phase::disturbed : Phase::recovering;
}

std::vector<bench_cases::UpdateCase> instruction_cases() {
  std::vector<bench_cases::UpdateCase> cases = bench_cases::update_cases();
  const bench_cases::UpdateCase& window = cases[1];  // FFOTSMCSPO, Panda, 50-term window
  // the limit reached, and the paper's literal observer (explicit Euler, a constant cost)
  cases.insert(cases.begin() + 2,
               {{window.type, "torque_limit: 20 N m (saturating)", window.plant, window.plant_yaml,
                 window.sample_time,
                 "{memory: window, window_terms: 50, torque_limit: [20, 20, 20, 20, 20, 20, 20]}"},
                {window.type, "spo_method: explicit_euler, feed: hold", window.plant,
                 window.plant_yaml, window.sample_time,
                 "{memory: window, window_terms: 50, spo_method: explicit_euler, spo_feed: hold}"}});
  return cases;
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

#if ROBOSMC_HAVE_CALLGRIND

// the Ir of callgrind's dump `file` (its "summary:" line); the file is removed
double read_dump(const fs::path& file) {
  std::ifstream in(file);
  if (!in)
    throw std::runtime_error("no callgrind dump " + file.string() +
                             " (is this process running under valgrind --tool=callgrind?)");
  std::string line;
  double ir = -1.0;
  while (std::getline(in, line))
    if (line.rfind("summary:", 0) == 0) {
      ir = std::stod(line.substr(8));
      break;
    }
  in.close();
  fs::remove(file);
  if (ir < 0.0) throw std::runtime_error("callgrind dump " + file.string() + " has no summary");
  return ir;
}

// the child, under callgrind: every case's per-call counts
nlohmann::json count_instructions(bool quick, const fs::path& dir) {
  const int warmup = quick ? 50 : 200, calls = quick ? 300 : 2000;
  int dumps = 0;
  nlohmann::json cases = nlohmann::json::array();
  for (const bench_cases::UpdateCase& u : instruction_cases()) {
    auto c = bench_cases::make_controller(u);
    const Eigen::Index n = c->dof();
    const Vector q0 = bench_cases::start_position(n);
    bench_cases::UpdateInput in(n);
    Vector tau(n);
    in.x.q = q0;
    c->reset(in.x, 0.0);
    for (int k = 0; k < warmup; ++k) {  // not counted: first calls bind symbols, fill histories
      in.set(q0, u.sample_time, k, 0.0);
      (void)c->update({in.t, in.x, in.r}, tau);
    }
    std::vector<double> ir(static_cast<std::size_t>(calls));
    std::vector<Status> status(ir.size());
    for (int k = 0; k < calls; ++k) {
      in.set(q0, u.sample_time, warmup + k,
             phase_of(k, calls) == Phase::disturbed ? kDisturbance : 0.0);
      const ControlInput input{in.t, in.x, in.r};
      CALLGRIND_TOGGLE_COLLECT;
      const Status s = c->update(input, tau);
      CALLGRIND_TOGGLE_COLLECT;
      CALLGRIND_DUMP_STATS;
      const auto i = static_cast<std::size_t>(k);
      ir[i] = read_dump(dir / ("cg." + std::to_string(++dumps)));
      status[i] = s;
    }
    std::vector<double> by_phase[3];
    for (int k = 0; k < calls; ++k)
      by_phase[static_cast<int>(phase_of(k, calls))].push_back(ir[static_cast<std::size_t>(k)]);
    const auto worst = std::max_element(ir.begin(), ir.end()) - ir.begin();
    const double median = median_of(ir);
    const int worst_k = static_cast<int>(worst);
    cases.push_back(
        {{"controller", u.type},
         {"variant", u.variant},
         {"plant", u.plant},
         {"dof", n},
         {"calls", calls},
         {"median_ir", median},
         {"tracking_median_ir", median_of(by_phase[0])},
         {"tracking_max_ir", *std::max_element(by_phase[0].begin(), by_phase[0].end())},
         {"disturbed_median_ir", median_of(by_phase[1])},
         {"recovering_median_ir", median_of(by_phase[2])},
         {"max_ir", ir[static_cast<std::size_t>(worst)]},
         {"max_sample", worst_k},
         {"max_phase", to_string(phase_of(worst_k, calls))},
         {"max_status", std::string(robosmc::to_string(status[static_cast<std::size_t>(worst)]))},
         {"max_over_median", ir[static_cast<std::size_t>(worst)] / median},
         {"target_max_over_median", kWorstOverMedianTarget},
         {"target_met", ir[static_cast<std::size_t>(worst)] / median <= kWorstOverMedianTarget}});
  }
  int met = 0;
  for (const auto& c : cases) met += c["target_met"].get<bool>() ? 1 : 0;
  return {{"quick", quick},
          {"warmup", warmup},
          {"calls", calls},
          {"disturbance_rad", kDisturbance},
          {"counter", "callgrind Ir (instructions executed), each update() call alone"},
          {"cases", cases},
          {"targets", cases.size()},
          {"targets_met", met}};
}

#endif

// the folder of PATH holding an executable `name`, or ""
std::string find_in_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

// runs argv with `variable`=`value` added to the environment; the exit status (-1: not started)
int spawn_and_wait(const std::vector<std::string>& argv, const std::string& assignment) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<char*> env;
  for (char** e = environ; *e != nullptr; ++e) env.push_back(*e);
  env.push_back(const_cast<char*>(assignment.c_str()));
  env.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), env.data()) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status)
                           : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

void print_instruction_table(const nlohmann::json& j, std::ostream& out) {
  char line[320];
  out << "update() instructions (" << j["counter"].get<std::string>() << "), "
      << j["calls"].get<int>() << " calls after " << j["warmup"].get<int>()
      << " uncounted: tracking, then 10 % disturbed (measurement "
      << format_fixed(j["disturbance_rad"].get<double>(), 1)
      << " rad off: observers leave their layers, laws reach, the limited FFOTSMCSPO saturates), "
         "then recovering\n";
  std::snprintf(line, sizeof(line), "  %-23s %-40s %-17s %8s %8s %9s %8s %8s %8s  %-30s %7s  %s\n",
                "controller", "variant", "plant", "median", "tracking", "track max", "disturb",
                "recover", "max", "max at (sample, phase, status)", "max/med", "target (<= 3)");
  out << line;
  for (const auto& c : j["cases"]) {
    const std::string at = std::to_string(c["max_sample"].get<int>()) + ", " +
                           c["max_phase"].get<std::string>() + ", " +
                           c["max_status"].get<std::string>();
    std::snprintf(line, sizeof(line),
                  "  %-23s %-40s %-17s %8.0f %8.0f %9.0f %8.0f %8.0f %8.0f  %-30s %7s  %s\n",
                  c["controller"].get<std::string>().c_str(),
                  c["variant"].get<std::string>().c_str(), c["plant"].get<std::string>().c_str(),
                  c["median_ir"].get<double>(), c["tracking_median_ir"].get<double>(),
                  c["tracking_max_ir"].get<double>(), c["disturbed_median_ir"].get<double>(),
                  c["recovering_median_ir"].get<double>(), c["max_ir"].get<double>(), at.c_str(),
                  format_fixed(c["max_over_median"].get<double>(), 2).c_str(),
                  c["target_met"].get<bool>() ? "met" : "NOT met");
    out << line;
  }
  out << "  tracking: the inputs of the timed section (bench without --instructions); its max / "
         "median bounds what the code can add to that section's p99.9\n";
  out << "\ntargets: " << j["targets_met"].get<int>() << " of " << j["targets"].get<int>() << " met"
      << (j["quick"].get<bool>() ? " (--quick: fewer calls)" : "") << '\n';
}

}  // namespace

int run_instruction_bench(bool quick, const std::string& executable, std::ostream& out,
                          std::ostream& err, nlohmann::json& result) {
#if ROBOSMC_HAVE_CALLGRIND
  if (const char* dir = std::getenv(kDirVariable); dir != nullptr && RUNNING_ON_VALGRIND) {
    try {  // the child: measure, leave the figures for the parent
      write_file_atomic(fs::path(dir) / "result.json", count_instructions(quick, dir).dump());
      return kExitOk;
    } catch (const std::exception& e) {
      err << "robosmc bench --instructions: " << e.what() << '\n';
      return kExitFailure;
    }
  }
  const std::string valgrind = find_in_path("valgrind");
  if (valgrind.empty()) {
    err << "robosmc bench --instructions: needs valgrind on PATH (Debian package valgrind)\n";
    return kExitFailure;
  }
  // mkdtemp's template: six X's it replaces
  std::string tmpl =
      (fs::temp_directory_path() / ("robosmc_instructions_" + std::string(6, 'X'))).string();
  if (::mkdtemp(tmpl.data()) == nullptr) {
    err << "robosmc bench --instructions: cannot create a folder in "
        << fs::temp_directory_path().string() << '\n';
    return kExitFailure;
  }
  const fs::path dir = tmpl;
  std::vector<std::string> argv = {
      valgrind,           "-q",
      "--tool=callgrind", "--collect-atstart=no",
      "--dump-instr=no",  "--callgrind-out-file=" + (dir / "cg").string(),
      executable,         "bench",
      "--instructions"};
  if (quick) argv.push_back("--quick");
  const int status = spawn_and_wait(argv, std::string(kDirVariable) + "=" + dir.string());
  int code = kExitOk;
  try {
    if (status != 0)
      throw std::runtime_error(status < 0 ? "cannot start " + valgrind
                                          : executable + " under callgrind exited with status " +
                                                std::to_string(status));
    std::ifstream in(dir / "result.json");
    if (!in) throw std::runtime_error("the child wrote no result");
    result = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    err << "robosmc bench --instructions: " << e.what() << '\n';
    code = kExitFailure;
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  if (code == kExitOk) print_instruction_table(result, out);
  return code;
#else
  (void)quick;
  (void)executable;
  (void)out;
  (void)result;
  err << "robosmc bench --instructions: this robosmc was built without valgrind/callgrind.h "
         "(Debian package valgrind)\n";
  return kExitFailure;
#endif
}

}  // namespace robosmc::app
