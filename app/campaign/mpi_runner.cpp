// The MPI backend of `robosmc campaign` (compiled with ROBOSMC_WITH_MPI; a deliberate fallback at
// the end otherwise, for builds without MPI: an mpirun launch exits 2 saying so).
//
// Design. Rank 0 is the only process that opens the database. Its main thread is the only
// thread that calls MPI (MPI_THREAD_FUNNELED) and the only one that writes records; a second
// thread on rank 0 computes runs like any worker. The work queue is the list of runs to do and
// one index into it, shared by rank 0's own thread (which takes the next run under a mutex) and
// the workers (to whom the main thread hands the next run, one at a time, as each asks). The
// main thread loops: a worker's message (MPI_Iprobe) → hand that worker its next run (or stop),
// then write the record it brought; a record of rank 0's own thread → write it; nothing → wait
// up to kPoll (0.2 ms) on a condition variable that rank 0's thread signals. So rank 0 never sits
// idle while there are runs left (with 2 ranks, 2 runs are always in flight), and a worker waits
// for its next run about 0.2 ms plus a message and a scheduler slice: measured 1.5-2 ms per run
// on a loaded 2-core machine (3-3.6 ms with a 1 ms poll), beside runs of tens of milliseconds.
// The polling costs rank 0's core about 1-2 %. (A blocking MPI_Probe would spin in OpenMPI and
// take the core from rank 0's own runs.) A worker asks (kAsk), gets a run (kRun, the run's index in
// the campaign), computes run_one(campaign, registry, plan_run(campaign, i)) and sends the record
// as JSON text (app/campaign/record_json.hpp: doubles bit for bit), which is also its next ask;
// kStop ends it. A run that throws stops the campaign as in the threads path: the worker sends
// kFailed, rank 0 hands out no more runs, stops every worker as it reports, and exits 1 with the
// message; the records written stay (resume with --resume).
//
// Bad input: every rank reads and checks the campaign file (each needs it to plan its runs);
// the ranks agree with one MPI_Allreduce on the lowest rank with a problem, whose message rank 0
// prints, and every rank exits 2. The same for the database, which only rank 0 opens.
#include "app/campaign/mpi_runner.hpp"

#include <climits>
#include <cstdlib>
#include <iostream>
#include <string>

#include "app/scenario/exit_status.hpp"

#if defined(ROBOSMC_WITH_MPI)
// the C API only: without these, mpi.h included from C++ brings the removed C++ bindings (and
// their library)
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>

#include "app/campaign/record_json.hpp"
#endif

namespace robosmc::app {
namespace {

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  char* end = nullptr;
  const long x = std::strtol(v, &end, 10);
  return *end == '\0' && x >= 0 && x < INT_MAX ? static_cast<int>(x) : fallback;
}

}  // namespace

MpiLaunch mpi_launch() {
  MpiLaunch l;
  l.size = std::max(1, env_int("OMPI_COMM_WORLD_SIZE", 1));
  l.rank = env_int("OMPI_COMM_WORLD_RANK", 0);
  return l;
}

#if defined(ROBOSMC_WITH_MPI)

bool mpi_backend_built() {
  return true;
}

namespace {

// how long rank 0's main thread sleeps between looks for a worker's message
constexpr std::chrono::microseconds kPoll{200};

enum Tag : int {
  kAsk = 1,      // worker -> 0: ready for a run (no data)
  kRecord = 2,   // worker -> 0: a finished run's record (JSON text); ready for the next
  kFailed = 3,   // worker -> 0: a run threw (its message)
  kRun = 4,      // 0 -> worker: do this run (one uint64: the run's index in the campaign)
  kStop = 5,     // 0 -> worker: no more runs
  kProblem = 6,  // rank r -> 0: why rank r's input is bad (text)
};

// MPI_Init_thread and MPI_Finalize around one campaign (once per process).
class Session {
 public:
  Session() {
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided_);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
  }
  ~Session() { MPI_Finalize(); }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// Rank 0 may run a computing thread beside its MPI thread.
  bool threads() const { return provided_ >= MPI_THREAD_FUNNELED; }
  int rank = 0, size = 1;

 private:
  int provided_ = MPI_THREAD_SINGLE;
};

void send_text(const std::string& s, int to, int tag) {
  if (s.size() > static_cast<std::size_t>(INT_MAX)) throw RecordsError("a record of over 2 GB");
  MPI_Send(s.data(), static_cast<int>(s.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

// Receives the message `probed` describes.
std::string receive_text(const MPI_Status& probed) {
  int n = 0;
  MPI_Get_count(&probed, MPI_CHAR, &n);
  std::string s(static_cast<std::size_t>(n), '\0');
  MPI_Recv(s.data(), n, MPI_CHAR, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return s;
}

// Collective: true when no rank has a problem (an empty `problem` on every rank). Otherwise
// rank 0 prints the message of the lowest rank with one, and every rank gets false.
bool all_fine(const std::string& problem, const Session& s, std::ostream& err) {
  int mine = problem.empty() ? s.size : s.rank, first = s.size;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (first == s.size) return true;
  if (s.rank == first && first != 0) send_text(problem, 0, kProblem);
  if (s.rank == 0) {
    std::string message = problem;
    if (first != 0) {
      MPI_Status st;
      MPI_Probe(first, kProblem, MPI_COMM_WORLD, &st);
      message = "rank " + std::to_string(first) + ": " + receive_text(st);
    }
    err << "robosmc: " << message << '\n';
  }
  return false;
}

// A worker rank: asks for runs until told to stop. Returns its exit status.
int work(const Campaign& c, const Registry& registry) {
  int status = kExitOk;
  MPI_Send(nullptr, 0, MPI_CHAR, 0, kAsk, MPI_COMM_WORLD);
  const RunPlanner planner(c);
  for (;;) {
    std::uint64_t run = 0;
    MPI_Status st;
    MPI_Recv(&run, 1, MPI_UINT64_T, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
    if (st.MPI_TAG == kStop) break;
    std::string record;
    try {
      record = record_to_json(run_one(c, registry, planner.plan(run)));
    } catch (const std::exception& e) {
      send_text("run " + std::to_string(run) + ": " + e.what(), 0, kFailed);
      status = kExitFailure;
      continue;
    }
    send_text(record, 0, kRecord);
  }
  return status;
}

// What rank 0's two threads share.
struct Queue {
  std::mutex mutex;
  std::condition_variable finished_one;  // rank 0's thread -> the main thread
  std::size_t next = 0;                  // the next run to hand out, into `runs`
  std::deque<RunRecord> finished;        // rank 0's own records, for the main thread to write
  std::string failure;                   // the first failure; then no more runs are handed out
  bool local_done = false;               // rank 0's thread has ended

  std::optional<std::uint64_t> take(const std::vector<std::uint64_t>& runs) {
    std::lock_guard lock(mutex);
    if (!failure.empty() || next >= runs.size()) return std::nullopt;
    return runs[next++];
  }
  void fail(const std::string& message) {
    std::lock_guard lock(mutex);
    if (failure.empty()) failure = message;
  }
  bool failed() {
    std::lock_guard lock(mutex);
    return !failure.empty();
  }
};

// What rank 0's dispatch did.
struct Dispatched {
  std::string failure;                 // empty when every run was written
  std::vector<std::uint64_t> by_rank;  // records written per rank
};

// Rank 0: hands out `runs` to the workers and to its own thread, writes every record.
Dispatched dispatch(const Campaign& c, const Registry& registry,
                    const std::vector<std::uint64_t>& runs, CampaignRecords& records,
                    const std::string& execution, Progress& progress, const Session& s) {
  Queue q;
  auto compute = [&] {
    const RunPlanner planner(c);
    while (const std::optional<std::uint64_t> run = q.take(runs)) {
      try {
        RunRecord r = run_one(c, registry, planner.plan(*run));
        std::lock_guard lock(q.mutex);
        q.finished.push_back(std::move(r));
      } catch (const std::exception& e) {
        q.fail("run " + std::to_string(*run) + ": " + e.what());
      }
      q.finished_one.notify_one();
    }
    std::lock_guard lock(q.mutex);
    q.local_done = true;
    q.finished_one.notify_one();
  };
  std::thread local;
  try {
    if (s.threads() && !runs.empty()) local = std::thread(compute);
  } catch (const std::system_error&) {  // no thread: rank 0 only dispatches
  }
  if (!local.joinable()) q.local_done = true;
  std::vector<std::uint64_t> by_rank(static_cast<std::size_t>(s.size), 0);
  auto write = [&](const RunRecord& r, int rank) {
    if (q.failed()) return;  // after a failure, no more records
    try {
      records.write(r, execution);
      ++by_rank[static_cast<std::size_t>(rank)];
      progress.advance();
    } catch (const std::exception& e) {
      q.fail(e.what());
    }
  };

  int workers = s.size - 1;  // not stopped yet
  for (;;) {
    bool busy = false;
    // a worker's message: its next run first (so it never waits for the database), then its
    // record
    int flag = 0;
    MPI_Status st;
    if (workers > 0) MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      busy = true;
      const std::string text = receive_text(st);
      if (st.MPI_TAG == kFailed) q.fail("rank " + std::to_string(st.MPI_SOURCE) + ", " + text);
      if (const std::optional<std::uint64_t> run = q.take(runs)) {
        MPI_Send(&*run, 1, MPI_UINT64_T, st.MPI_SOURCE, kRun, MPI_COMM_WORLD);
      } else {
        MPI_Send(nullptr, 0, MPI_UINT64_T, st.MPI_SOURCE, kStop, MPI_COMM_WORLD);
        --workers;
      }
      if (st.MPI_TAG == kRecord) {
        try {
          write(record_from_json(text), st.MPI_SOURCE);
        } catch (const std::exception& e) {
          q.fail("rank " + std::to_string(st.MPI_SOURCE) + ": " + e.what());
        }
      }
    }
    // a record of rank 0's own thread
    std::optional<RunRecord> mine;
    {
      std::unique_lock lock(q.mutex);
      if (!q.finished.empty()) {
        mine = std::move(q.finished.front());
        q.finished.pop_front();
      } else if (!busy) {
        if (workers == 0 && q.local_done) break;
        q.finished_one.wait_for(lock, kPoll);
        continue;
      }
    }
    if (mine) write(*mine, 0);
  }
  if (local.joinable()) local.join();
  return {q.failure, by_rank};
}

}  // namespace

int run_campaign_mpi(const Registry& registry, const CampaignOptions& o, std::ostream& out,
                     std::ostream& err) {
  const Session s;
  // every rank: the campaign and the flags
  CheckedCampaign checked;
  std::string problem;
  try {
    checked = check_campaign(registry, o);
    if (o.jobs > 1)
      throw ScenarioError("--jobs " + std::to_string(o.jobs) +
                          " with mpirun: each process runs one run at a time; start more "
                          "processes instead (mpirun -np K)");
    if (o.only) throw ScenarioError("--only re-runs one run: run it without mpirun");
  } catch (const std::exception& e) {  // ScenarioError, or anything else: every rank must hear
    problem = e.what();
  }
  if (!all_fine(problem, s, err)) return kExitBadInput;
  const Campaign& c = checked.campaign;

  // rank 0: the database (the others wait to hear whether it opened)
  std::optional<CampaignRecords> records;
  if (s.rank == 0) {
    try {
      records.emplace(open_campaign_records(o, c));
    } catch (const std::exception& e) {
      problem = e.what();
    }
  }
  if (!all_fine(problem, s, err)) return kExitBadInput;
  if (s.rank != 0) return work(c, registry);

  // rank 0: the runs, then the statistics; after a failure it still dispatches (no runs), which
  // stops every worker
  std::string failure, execution;
  std::vector<std::uint64_t> runs;
  try {
    runs = runs_to_do(c, records->done(), checked.shard);
    execution = records->begin_execution(s.size);
  } catch (const std::exception& e) {
    failure = e.what();
    runs.clear();
  }
  Progress progress = campaign_progress(runs.size(), o.quiet, err);
  const Dispatched d = dispatch(c, registry, runs, *records, execution, progress, s);
  if (failure.empty()) failure = d.failure;
  if (failure.empty()) {
    try {
      progress.finish();
      finish_campaign(*records, o, out);
      if (!o.quiet) {
        out << "runs by rank:";
        for (std::size_t r = 0; r < d.by_rank.size(); ++r)
          out << (r ? ", " : " ") << d.by_rank[r] << " on " << r;
        out << '\n';
      }
    } catch (const std::exception& e) {
      failure = e.what();
    }
  }
  if (!failure.empty()) {
    err << "robosmc: " << failure << '\n';
    return kExitFailure;
  }
  return kExitOk;
}

#else  // without MPI: say so, once

bool mpi_backend_built() {
  return false;
}

int run_campaign_mpi(const Registry&, const CampaignOptions&, std::ostream&, std::ostream& err) {
  const MpiLaunch l = mpi_launch();
  if (l.rank == 0)
    err << "robosmc: campaign launched by mpirun as " << l.size
        << " processes, but this robosmc is built without MPI (configure with -DROBOSMC_MPI=ON); "
           "each process would run the whole campaign. Run it without mpirun (--jobs N), or as "
           "shards (--shard i/N, then campaign merge)\n";
  return kExitBadInput;
}

#endif

}  // namespace robosmc::app
