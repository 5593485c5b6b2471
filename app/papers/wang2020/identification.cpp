// `robosmc reproduce wang2020`, section (0): the diagonal model M_o, C_o identified on the Panda
// plant from an excitation run, beside the paper's values and the read-off stand-in it replaces;
// then gravity told from inertia: the model's g(q) subtracted, and a two-sine excitation with a
// stiffness column (NOT IN THE PAPER).
#include <cmath>
#include <filesystem>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/output/output_folder.hpp"
#include "app/output/timeseries.hpp"
#include "app/output/table.hpp"
#include "app/papers/catalog.hpp"
#include "app/papers/wang2020/wang2020.hpp"
#include "app/scenario/exit_status.hpp"
#include "app/scenario/scenario.hpp"
#include "robosmc/control/truth_signals.hpp"
#include "robosmc/estimation/diagonal_identification.hpp"

namespace robosmc::app {
namespace {

// the paper's own M_o, C_o (§2.1) and the earlier read-off stand-in (diag M(q_home), MJCF damping)
const double kPaperMo[7] = {0.213, 1.159, 0.171, 0.328, 0.0643, 0.057, 0.064};
const double kPaperCo[7] = {2.47, 10.359, 0.849, 2.21, 0.555, 0.56, 0.56};
constexpr double kReadOffCo = 1.0;  // the MJCF joint damping [N m s/rad]
constexpr double kSkip = 2.0;       // s of start-up transient left out of the fit

// Wraps the excitation controller; logs the measured q̇ it was given (what an experimenter
// records) and, as a simulation-only truth signal, the true q̈ (to check the difference against).
class ExcitationProbe final : public Controller, public TruthSignalSource {
 public:
  explicit ExcitationProbe(Controller& inner) : inner_(inner) {
    const Eigen::Index n = inner.dof();
    std::vector<std::string> measured, truth;
    for (Eigen::Index i = 1; i <= n; ++i) {
      measured.push_back("qdot_" + std::to_string(i));
      truth.push_back("qddot_true_" + std::to_string(i));
    }
    set_dof(n, measured);
    set_truth_signal_names(truth);
    qdot_ = Vector::Zero(n);
  }
  std::string_view type() const noexcept override { return "excitation_probe"; }
  void signals(Eigen::Ref<Vector> out) const noexcept override { out = qdot_; }
  void truth_signals(const JointState&, const Vector& qddot, const Vector&,
                     Eigen::Ref<Vector> out) const noexcept override {
    out = qddot;
  }

 protected:
  void do_reset(const JointState& x0, double t0) noexcept override {
    inner_.reset(x0, t0);
    qdot_.setZero();
  }
  Status compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept override {
    qdot_ = in.measured.qdot;
    return inner_.update(in, tau);
  }

 private:
  Controller& inner_;
  Vector qdot_;
};

Eigen::Index column(const RunLog& log, const std::string& name) {
  if (const auto j = log.column(name)) return *j;
  throw std::runtime_error("no column " + name);
}

// an excitation run's samples after the first kSkip s, as an experimenter logs them, and the
// simulator's truth beside them
struct Excitation {
  Matrix q, qdot, qdd_diff, qdd_true, tau, gravity;  // N × n; gravity: the model's g(q_k)
  Vector diag_home;  // diag M(q_home)
  Eigen::Index samples = 0;
};

int excite(const std::string& scenario, const std::string& out_dir,
           const std::vector<std::string>& overrides, std::ostream& err, Excitation& x) {
  Scenario sc;
  try {
    sc = load_scenario(scenario, registry(), {overrides, {}});
  } catch (const ScenarioError& e) {
    err << e.what() << '\n';
    return kExitBadInput;
  }
  Controller& pd = *sc.controllers.at(0).controller;
  ExcitationProbe probe(pd);
  const RunResult r = sc.simulator.run(probe);
  if (r.status != RunStatus::ok) {
    err << scenario << ": identification run " << to_string(r.status) << ": " << r.message
        << '\n';
    return kExitFailure;
  }
  std::filesystem::create_directories(out_dir);
  write_timeseries_file(
      out_dir + "/" + timeseries_file_name("excitation", sc.log.format), r.log,
      log_stride(sc.simulator.params().sample_time, sc.log.rate), sc.log.format);
  const Eigen::Index n = sc.dof;
  const double h = sc.simulator.params().sample_time;
  const auto k0 = static_cast<Eigen::Index>(std::lround(kSkip / h));
  const Eigen::Index N = r.log.data.rows() - 1 - k0;  // k0 … rows − 2 (central difference)
  x.q.resize(N, n);
  x.qdot.resize(N, n);
  x.qdd_diff.resize(N, n);
  x.qdd_true.resize(N, n);
  x.tau.resize(N, n);
  x.gravity.resize(N, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const std::string s = std::to_string(j + 1);
    const Eigen::Index p = column(r.log, "q_" + s), v = column(r.log, "qdot_" + s),
                       a = column(r.log, "qddot_true_" + s), t = column(r.log, "tau_" + s);
    for (Eigen::Index i = 0; i < N; ++i) {
      const Eigen::Index k = k0 + i;
      x.q(i, j) = r.log.data(k, p);
      x.qdot(i, j) = r.log.data(k, v);
      x.qdd_diff(i, j) = (r.log.data(k + 1, v) - r.log.data(k - 1, v)) / (2.0 * h);
      x.qdd_true(i, j) = r.log.data(k, a);
      x.tau(i, j) = r.log.data(k, t);
    }
  }
  RobotModel& model = sc.simulator.plant().model();
  Vector q(n), g(n);
  for (Eigen::Index i = 0; i < N; ++i) {
    q = x.q.row(i).transpose();
    model.gravity(q, g);
    x.gravity.row(i) = g.transpose();
  }
  x.samples = N;
  Vector q_home(n);  // the run starts at home
  for (Eigen::Index j = 0; j < n; ++j)
    q_home[j] = r.log.data(0, column(r.log, "q_" + std::to_string(j + 1)));
  Matrix M(n, n);
  model.mass_matrix(q_home, M);
  x.diag_home = M.diagonal();
  return kExitOk;
}

struct Identification {
  DiagonalModel difference;  // q̈ by central difference of the measured q̇: what we use
  DiagonalModel truth;       // q̈ = the plant's true acceleration: the check
  Vector read_off_m;         // diag M(q_home)
  Vector qddot_error_rms;    // rms(central difference − true q̈) per joint [rad/s²]
  Vector qddot_rms;          // rms(true q̈) per joint [rad/s²]
  Eigen::Index samples = 0;
  // gravity told from inertia (NOT IN THE PAPER): the one-sine run with the model's g(q)
  // subtracted; the two-sine run with a stiffness column, and with g(q) subtracted
  DiagonalModel one_sine_minus_g, multisine_stiffness, multisine_minus_g;
};

int identify(const std::string& scenario, const std::string& multisine, const std::string& out_dir,
             const std::vector<std::string>& overrides, std::ostream& err, Identification& id) {
  Excitation one, two;
  if (int st = excite(scenario, out_dir, overrides, err, one)) return st;
  if (int st = excite(multisine, out_dir + "/multisine", overrides, err, two)) return st;
  id.samples = one.samples;
  id.qddot_error_rms =
      ((one.qdd_diff - one.qdd_true).array().square().colwise().mean()).sqrt().transpose();
  id.qddot_rms = (one.qdd_true.array().square().colwise().mean()).sqrt().transpose();
  id.read_off_m = one.diag_home;
  DiagonalFit minus_g_one, stiffness, minus_g_two;
  minus_g_one.known_torque = &one.gravity;
  stiffness.q = &two.q;
  minus_g_two.known_torque = &two.gravity;
  const struct {
    const Excitation& x;
    const Matrix& qdd;
    DiagonalFit fit;
    DiagonalModel& model;
  } fits[] = {{one, one.qdd_diff, {}, id.difference},
              {one, one.qdd_true, {}, id.truth},
              {one, one.qdd_diff, minus_g_one, id.one_sine_minus_g},
              {two, two.qdd_diff, stiffness, id.multisine_stiffness},
              {two, two.qdd_diff, minus_g_two, id.multisine_minus_g}};
  for (const auto& f : fits)
    if (auto e = identify_diagonal_model(f.x.qdot, f.qdd, f.x.tau, f.model, f.fit)) {
      err << "identification: " << e->message << '\n';
      return kExitFailure;
    }
  return kExitOk;
}

void identification_section(const Identification& id, std::ostream& out) {
  out << "(0) identified diagonal model on the Panda plant: PD + gravity compensation tracking one\n"
         "    sine per joint about home (scenarios/wang2020/panda_identification.yaml), q̈ by a central\n"
         "    difference of the measured q̇, tau_j = M_o,j q̈_j + C_o,j q̇_j + b_j by least squares\n"
         "    (QR), "
      << id.samples << " samples after the first 2 s; check: the same fit on the true q̈\n";
  out << "      joint  M_o      C_o      b        R²      rms res  | true q̈: M_o    C_o     R²     "
         "| diag M(home)  paper M_o  paper C_o\n";
  // (the header is aligned by eye: R² and q̈ take more bytes than columns)
  const Table table({{"", 7},
                     {"", 9},
                     {"", 9},
                     {"", 9},
                     {"", 8},
                     {"", 9, Align::left, "|          "},
                     {"", 8},
                     {"", 8},
                     {"", 7, Align::left, "| "},
                     {"", 14},
                     {"", 11},
                     {""}},
                    "      ");
  for (Eigen::Index j = 0; j < id.difference.m_o.size(); ++j) {
    const auto& d = id.difference;
    const auto& t = id.truth;
    table.row(out, {std::to_string(j + 1), format_fixed(d.m_o[j], 4), format_fixed(d.c_o[j], 4),
                    format_fixed(d.b[j], 3), format_fixed(d.r_squared[j], 4),
                    format_general(d.residual_rms[j], 3), format_fixed(t.m_o[j], 4),
                    format_fixed(t.c_o[j], 4), format_fixed(t.r_squared[j], 4),
                    format_fixed(id.read_off_m[j], 4), format_general(kPaperMo[j], 4),
                    format_general(kPaperCo[j], 4)});
  }
  out << "      central difference vs true q̈: rms error / rms q̈ per joint:";
  for (Eigen::Index j = 0; j < id.qddot_rms.size(); ++j)
    out << ' ' << format_general(id.qddot_error_rms[j] / id.qddot_rms[j], 2);
  out << "\n      (read-off stand-in it replaces: M_o = diag M(home), C_o = " << kReadOffCo
      << " N m s/rad, the MJCF joint damping)\n";
  out << "    NOT IN THE PAPER: gravity told from inertia. The fit above reads gravity's slope about "
         "home as\n"
         "    inertia (one sine: q - q_home = -q̈/omega^2); the same fit on tau - g(q) (the model's "
         "gravity, what the\n"
         "    PD's compensation applied), and on two sines per joint "
         "(panda_identification_multisine.yaml) with a\n"
         "    stiffness column K_j q_j, or on tau - g(q); q̈ by central difference in each:\n";
  const Table g({{"      joint", 13},
                 {"M_o (above)", 13},
                 {"one sine, tau - g", 19},
                 {"two sines: M_o", 16},
                 {"K [N m/rad]", 13},
                 {"R²", 8},
                 {"two sines, tau - g", 20},
                 {"diag M(home)"}});
  g.header(out);
  for (Eigen::Index j = 0; j < id.difference.m_o.size(); ++j)
    g.row(out, {"      " + std::to_string(j + 1), format_fixed(id.difference.m_o[j], 4),
                format_fixed(id.one_sine_minus_g.m_o[j], 4),
                format_fixed(id.multisine_stiffness.m_o[j], 4),
                format_general(id.multisine_stiffness.k[j], 3),
                format_fixed(id.multisine_stiffness.r_squared[j], 4),
                format_fixed(id.multisine_minus_g.m_o[j], 4), format_fixed(id.read_off_m[j], 4)});
}

}  // namespace

int reproduce_wang2020_identification(const std::string& scenario, const std::string& multisine,
                                      const std::string& out_dir,
                                      const std::vector<std::string>& overrides, std::ostream& out,
                                      std::ostream& err) {
  Identification id;
  if (int st = identify(scenario, multisine, out_dir, overrides, err, id)) return st;
  identification_section(id, out);
  return kExitOk;
}

}  // namespace robosmc::app
