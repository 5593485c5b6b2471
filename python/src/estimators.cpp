// robosmc.Model (RobotModel: analytic plants by the registry, MJCF/URDF through MuJoCo),
// the Levant differentiator, the sliding perturbation observer, the fractional operators
// (Grünwald–Letnikov window / full memory, the sum-of-exponentials fast operator) and the
// trajectories. Each is the library's object; the methods convert and check shapes, nothing more.

#include <cmath>
#include <limits>

#include "app/papers/registry.hpp"
#include "app/scenario/registry.hpp"
#include "python/src/bindings.hpp"
#include "robosmc/estimation/levant_differentiator.hpp"
#include "robosmc/estimation/sliding_perturbation_observer.hpp"
#include "robosmc/fractional/grunwald_letnikov.hpp"
#include "robosmc/fractional/soe_operator.hpp"
#include "robosmc/model/mujoco_model.hpp"
#include "robosmc/model/robot_model.hpp"
#include "robosmc/sim/trajectory.hpp"

namespace robosmc::python {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

Vector vec(RobotModel& m, py::handle obj, const char* name) { return to_vector(obj, name, m.dof()); }

// out[k] = op.update(x[k]) for every sample of a 1-D array-like
template <typename Op>
py::array_t<double> apply_each(Op& op, py::handle x) {
  const Vector in = to_vector(x, "x");
  py::array_t<double> out(in.size());
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (Eigen::Index k = 0; k < in.size(); ++k) o[k] = op.update(in[k]);
  }
  return out;
}

template <typename E>
E word(const std::string& w, const char* name, std::initializer_list<std::pair<const char*, E>> words) {
  std::string known;
  for (const auto& [text, value] : words) {
    if (w == text) return value;
    known += (known.empty() ? "" : ", ") + std::string(text);
  }
  throw ValidationError(std::string(name) + " = '" + w + "' must be one of " + known);
}

GlParams gl_params(double order, double sample_time, py::object terms, py::object max_duration,
                   bool caputo) {
  GlParams p;
  p.order = order;
  p.sample_time = sample_time;
  p.caputo = caputo;
  if (!terms.is_none() && !max_duration.is_none())
    throw py::value_error("terms and max_duration: give one (a window of N terms, or the full "
                          "memory over max_duration seconds)");
  if (!max_duration.is_none())
    p.memory = GlMemory::full(to_double(max_duration, "max_duration"));
  else if (!terms.is_none()) {
    const long n = terms.cast<long>();
    if (n < 1) throw ValidationError("terms = " + std::to_string(n) + " must be >= 1");
    p.memory = GlMemory::window(static_cast<std::size_t>(n));
  }
  return p;
}

}  // namespace

void bind_estimators(py::module_& m) {
  // ---- models --------------------------------------------------------------------------------
  py::class_<RobotModel>(
      m, "Model",
      "A manipulator model (model/robot_model.hpp): M(q) qdd + C(q, qd) qd + g(q) + F_v qd + "
      "F_c sign(qd) = tau. Model(plant) builds a plant type's model from its dict, as a "
      "scenario's plant: key (robosmc list TYPE gives the keys); Model.load(path) reads an MJCF "
      "or URDF file through MuJoCo. Arguments are arrays of shape (dof,) [rad, rad/s, N m].")
      .def(py::init([](py::dict plant, py::object base_dir) {
             const app::YamlNode node(to_yaml(plant, "plant"), "", "<plant dict>");
             const std::string dir = base_dir.is_none() ? "" : to_path(base_dir);
             auto model = app::registry().plant_type(node).model(node, dir);
             node.reject_unknown_keys();
             return model;
           }),
           py::arg("plant"), py::arg("base_dir") = py::none())
      .def_static(
          "load",
          [](py::object path, const std::string& ee_site, const std::string& ee_body) {
            MujocoModelOptions o;
            o.ee_site = ee_site;
            o.ee_body = ee_body;
            const std::string p = to_path(path);
            try {
              return std::unique_ptr<RobotModel>(MujocoModel::load(p, o));
            } catch (const std::runtime_error& e) {
              throw ValidationError(e.what());
            }
          },
          py::arg("path"), py::arg("ee_site") = "ee", py::arg("ee_body") = "",
          "load(path, ee_site='ee', ee_body='') -> Model: an MJCF or URDF file through MuJoCo")
      .def_property_readonly("name", &RobotModel::name)
      .def_property_readonly("dof", &RobotModel::dof)
      .def("clone", &RobotModel::clone, "an independent copy")
      .def("mass_matrix",
           [](RobotModel& s, py::object q) {
             Matrix M(s.dof(), s.dof());
             s.mass_matrix(vec(s, q, "q"), M);
             return to_array(M);
           },
           py::arg("q"), "M(q), (dof, dof) [kg m^2]")
      .def("coriolis_matrix",
           [](RobotModel& s, py::object q, py::object qd) {
             Matrix C(s.dof(), s.dof());
             s.coriolis_matrix(vec(s, q, "q"), vec(s, qd, "qdot"), C);
             return to_array(C);
           },
           py::arg("q"), py::arg("qdot"), "C(q, qdot), (dof, dof): Christoffel-symbol Coriolis matrix")
      .def("coriolis",
           [](RobotModel& s, py::object q, py::object qd) {
             Matrix C(s.dof(), s.dof());
             const Vector v = vec(s, qd, "qdot");
             s.coriolis_matrix(vec(s, q, "q"), v, C);
             return to_array(Vector(C * v));
           },
           py::arg("q"), py::arg("qdot"), "C(q, qdot) qdot [N m]")
      .def("gravity",
           [](RobotModel& s, py::object q) {
             Vector g(s.dof());
             s.gravity(vec(s, q, "q"), g);
             return to_array(g);
           },
           py::arg("q"), "g(q) [N m]")
      .def("bias",
           [](RobotModel& s, py::object q, py::object qd) {
             Vector h(s.dof());
             s.bias(vec(s, q, "q"), vec(s, qd, "qdot"), h);
             return to_array(h);
           },
           py::arg("q"), py::arg("qdot"), "C(q, qdot) qdot + g(q) [N m] (no friction)")
      .def("friction",
           [](RobotModel& s, py::object qd) {
             Vector f(s.dof());
             s.friction(vec(s, qd, "qdot"), f);
             return to_array(f);
           },
           py::arg("qdot"), "F_v qdot + F_c sign(qdot) [N m]")
      .def("forward_dynamics",
           [](RobotModel& s, py::object q, py::object qd, py::object tau) {
             Vector a(s.dof());
             s.forward_dynamics(vec(s, q, "q"), vec(s, qd, "qdot"), vec(s, tau, "tau"), a);
             return to_array(a);
           },
           py::arg("q"), py::arg("qdot"), py::arg("tau"), "qddot = M^-1 (tau - C qdot - g - friction)")
      .def("inverse_dynamics",
           [](RobotModel& s, py::object q, py::object qd, py::object qdd) {
             Vector t(s.dof());
             s.inverse_dynamics(vec(s, q, "q"), vec(s, qd, "qdot"), vec(s, qdd, "qddot"), t);
             return to_array(t);
           },
           py::arg("q"), py::arg("qdot"), py::arg("qddot"), "tau = M qddot + C qdot + g + friction")
      .def("kinetic_energy",
           [](RobotModel& s, py::object q, py::object qd) {
             return s.kinetic_energy(vec(s, q, "q"), vec(s, qd, "qdot"));
           },
           py::arg("q"), py::arg("qdot"), "1/2 qdot' M qdot [J]")
      .def("potential_energy",
           [](RobotModel& s, py::object q) { return s.potential_energy(vec(s, q, "q")); },
           py::arg("q"), "[J]")
      .def_property_readonly("has_end_effector", &RobotModel::has_end_effector)
      .def("end_effector_position",
           [](RobotModel& s, py::object q) {
             if (!s.has_end_effector()) throw py::value_error("the model has no end effector");
             return to_array(Vector(s.end_effector_position(vec(s, q, "q"))));
           },
           py::arg("q"), "world position of the end effector [m], shape (3,)")
      .def_property_readonly("q_min", [](const RobotModel& s) { return to_array(s.q_min()); })
      .def_property_readonly("q_max", [](const RobotModel& s) { return to_array(s.q_max()); })
      .def_property_readonly("torque_limit",
                             [](const RobotModel& s) { return to_array(s.torque_limit()); })
      .def_property_readonly("viscous_friction",
                             [](const RobotModel& s) { return to_array(s.viscous_friction()); })
      .def_property_readonly("coulomb_friction",
                             [](const RobotModel& s) { return to_array(s.coulomb_friction()); })
      .def("set_friction",
           [](RobotModel& s, py::object v, py::object c) {
             check(s.set_friction(vec(s, v, "viscous"), vec(s, c, "coulomb")));
           },
           py::arg("viscous"), py::arg("coulomb"))
      .def("set_torque_limit",
           [](RobotModel& s, py::object t) { check(s.set_torque_limit(vec(s, t, "tau_max"))); },
           py::arg("tau_max"))
      .def("set_joint_limits",
           [](RobotModel& s, py::object lo, py::object hi) {
             check(s.set_joint_limits(vec(s, lo, "q_min"), vec(s, hi, "q_max")));
           },
           py::arg("q_min"), py::arg("q_max"))
      .def("__repr__", [](const RobotModel& s) {
        return "<robosmc.Model '" + s.name() + "' dof=" + std::to_string(s.dof()) + ">";
      });

  // ---- the Levant differentiator -------------------------------------------------------------
  py::class_<LevantDifferentiator>(
      m, "LevantDifferentiator",
      "Levant's arbitrary-order robust exact differentiator (estimation/levant_differentiator.hpp): "
      "estimates f, f', ..., f^(order) from samples of f.")
      .def(py::init([](int order, double lipschitz, double sample_time, py::object lambda,
                       const std::string& discretization, bool proper) {
             LevantParams p;
             p.order = order;
             p.lipschitz = lipschitz;
             p.sample_time = sample_time;
             if (!lambda.is_none()) {
               const Vector l = to_vector(lambda, "lambda");
               p.lambda.assign(l.data(), l.data() + l.size());
             }
             p.discretization = word<DifferentiatorDiscretization>(
                 discretization, "discretization",
                 {{"implicit_euler", DifferentiatorDiscretization::implicit_euler},
                  {"explicit_euler", DifferentiatorDiscretization::explicit_euler}});
             p.proper_discretization = proper;
             auto d = std::make_unique<LevantDifferentiator>();
             check(d->configure(p));
             return d;
           }),
           py::arg("order") = 2, py::arg("lipschitz") = 1.0, py::arg("sample_time") = 1e-3,
           py::arg("lambda_") = py::none(), py::arg("discretization") = "implicit_euler",
           py::arg("proper_discretization") = true,
           "LevantDifferentiator(order=2, lipschitz=1.0 [unit of f/s^(order+1)], sample_time=1e-3 "
           "[s], lambda_=None (Levant's coefficients), discretization='implicit_euler' or "
           "'explicit_euler', proper_discretization=True)")
      .def(
          "reset",
          [](LevantDifferentiator& d, double f0, py::object z) {
            if (z.is_none()) return d.reset(f0);
            const Vector v = to_vector(z, "z", d.order() + 1);
            d.reset(f0, {v.data(), static_cast<std::size_t>(v.size())});
          },
          py::arg("f0"), py::arg("z") = py::none(), "reset(f0, z=None): z = (z_0 .. z_order)")
      .def("update", &LevantDifferentiator::update, py::arg("f"), py::arg("lipschitz") = kNan,
           "update(f, lipschitz=nan) -> Status: one sample (a finite lipschitz: this step's L)")
      .def(
          "apply",
          [](LevantDifferentiator& d, py::object x) {
            const Vector in = to_vector(x, "x");
            const int n = d.order() + 1;
            py::array_t<double> out({static_cast<py::ssize_t>(in.size()), static_cast<py::ssize_t>(n)});
            auto w = out.mutable_unchecked<2>();
            {
              py::gil_scoped_release release;
              for (Eigen::Index k = 0; k < in.size(); ++k) {
                (void)d.update(in[k]);
                for (int i = 0; i < n; ++i) w(k, i) = d.z(i);
              }
            }
            return out;
          },
          py::arg("x"),
          "apply(x) -> array (len(x), order+1): update() on every sample, the estimates "
          "z_0..z_order after each")
      .def("z", &LevantDifferentiator::z, py::arg("i"), "estimate of f^(i)")
      .def_property_readonly("state",
                             [](const LevantDifferentiator& d) {
                               const auto s = d.state();
                               py::array_t<double> a(static_cast<py::ssize_t>(s.size()));
                               std::copy(s.begin(), s.end(), a.mutable_data());
                               return a;
                             })
      .def_property_readonly("order", &LevantDifferentiator::order)
      .def_property_readonly("status", &LevantDifferentiator::status)
      .def_property_readonly("sliding", &LevantDifferentiator::sliding)
      .def_property_readonly("sigma", &LevantDifferentiator::sigma)
      .def_property_readonly("steps", &LevantDifferentiator::steps)
      .def_property_readonly("lambda_", [](const LevantDifferentiator& d) {
        const auto s = d.lambda();
        return std::vector<double>(s.begin(), s.end());
      });

  // ---- the sliding perturbation observer -----------------------------------------------------
  py::class_<SlidingPerturbationObserver>(
      m, "SlidingPerturbationObserver",
      "The sliding perturbation observer of one joint (estimation/sliding_perturbation_observer."
      "hpp): from the position x1 and the control ubar, estimates x1, x2 and the perturbation psi.")
      .def(py::init([](double eta, double g1, double g2, double epsilon0, double sample_time,
                       const std::string& method, const std::string& feed, int substeps) {
             SpoParams p;
             p.eta = eta;
             p.g1 = g1;
             p.g2 = g2;
             p.epsilon0 = epsilon0;
             p.sample_time = sample_time;
             p.method = word<SpoMethod>(method, "method",
                                        {{"exact", SpoMethod::exact},
                                         {"explicit_euler", SpoMethod::explicit_euler}});
             p.feed = word<SpoFeed>(feed, "feed",
                                    {{"hold", SpoFeed::hold},
                                     {"linear", SpoFeed::linear},
                                     {"quadratic", SpoFeed::quadratic}});
             p.substeps = substeps;
             auto o = std::make_unique<SlidingPerturbationObserver>();
             check(o->configure(p));
             return o;
           }),
           py::arg("eta") = 10.0, py::arg("g1") = 1.0, py::arg("g2") = 400.0,
           py::arg("epsilon0") = 1e-3, py::arg("sample_time") = 1e-3, py::arg("method") = "exact",
           py::arg("feed") = "linear", py::arg("substeps") = 1,
           "SlidingPerturbationObserver(eta=10 [1/s], g1=1 [rad/s], g2=400 [rad/s^2], "
           "epsilon0=1e-3 [rad], sample_time=1e-3 [s], method='exact'|'explicit_euler', "
           "feed='linear'|'hold'|'quadratic', substeps=1)")
      .def("reset", &SlidingPerturbationObserver::reset, py::arg("x1"), py::arg("x2") = 0.0,
           py::arg("psi") = 0.0)
      .def("update", &SlidingPerturbationObserver::update, py::arg("x1"), py::arg("ubar"),
           py::arg("x1dot") = 0.0, "update(x1, ubar, x1dot=0) -> Status")
      .def(
          "apply",
          [](SlidingPerturbationObserver& o, py::object x1, py::object ubar) {
            const Vector a = to_vector(x1, "x1");
            const Vector u = to_vector(ubar, "ubar", a.size());
            py::array_t<double> out({static_cast<py::ssize_t>(a.size()), py::ssize_t{3}});
            auto w = out.mutable_unchecked<2>();
            {
              py::gil_scoped_release release;
              for (Eigen::Index k = 0; k < a.size(); ++k) {
                (void)o.update(a[k], u[k]);
                w(k, 0) = o.x1_hat();
                w(k, 1) = o.x2_hat();
                w(k, 2) = o.psi_hat();
              }
            }
            return out;
          },
          py::arg("x1"), py::arg("ubar"),
          "apply(x1, ubar) -> array (N, 3): update() on every sample; columns x1_hat, x2_hat, "
          "psi_hat after each")
      .def_property_readonly("psi_hat", &SlidingPerturbationObserver::psi_hat)
      .def_property_readonly("x1_hat", &SlidingPerturbationObserver::x1_hat)
      .def_property_readonly("x2_hat", &SlidingPerturbationObserver::x2_hat)
      .def_property_readonly("x3_hat", &SlidingPerturbationObserver::x3_hat)
      .def_property_readonly("x1_error", &SlidingPerturbationObserver::x1_error)
      .def_property_readonly("status", &SlidingPerturbationObserver::status)
      .def_property_readonly("samples_outside_layer",
                             &SlidingPerturbationObserver::samples_outside_layer);

  // ---- fractional operators ------------------------------------------------------------------
  py::class_<GrunwaldLetnikov>(
      m, "GrunwaldLetnikov",
      "The Grünwald–Letnikov fractional derivative (order > 0) or integral (order < 0) of a "
      "sampled signal (fractional/grunwald_letnikov.hpp): a window of the last `terms` samples "
      "(the paper's truncated operator; default 50) or, with max_duration [s], the full memory.")
      .def(py::init([](double order, double sample_time, py::object terms,
                       py::object max_duration, bool caputo) {
             auto g = std::make_unique<GrunwaldLetnikov>();
             check(g->configure(gl_params(order, sample_time, terms, max_duration, caputo)));
             return g;
           }),
           py::arg("order") = 0.5, py::arg("sample_time") = 2e-3, py::arg("terms") = py::none(),
           py::arg("max_duration") = py::none(), py::arg("caputo") = false)
      .def("reset", &GrunwaldLetnikov::reset, py::arg("initial_value") = 0.0)
      .def("update", &GrunwaldLetnikov::update, py::arg("sample"), "update(x) -> value")
      .def("peek", &GrunwaldLetnikov::peek, py::arg("sample"))
      .def("apply", [](GrunwaldLetnikov& g, py::object x) { return apply_each(g, x); },
           py::arg("x"), "apply(x) -> array: update() on every sample of x, the values")
      .def_property_readonly("value", &GrunwaldLetnikov::value)
      .def_property_readonly("status", &GrunwaldLetnikov::status)
      .def_property_readonly("capacity", &GrunwaldLetnikov::capacity)
      .def_property_readonly("steps", &GrunwaldLetnikov::steps)
      .def_property_readonly("weights", [](const GrunwaldLetnikov& g) {
        const auto w = g.weights();
        py::array_t<double> a(static_cast<py::ssize_t>(w.size()));
        std::copy(w.begin(), w.end(), a.mutable_data());
        return a;
      });
  m.def("gl_weights",
        [](double order, std::size_t n) {
          const auto w = gl_weights(order, n);
          py::array_t<double> a(static_cast<py::ssize_t>(w.size()));
          std::copy(w.begin(), w.end(), a.mutable_data());
          return a;
        },
        py::arg("order"), py::arg("n"), "the Grünwald–Letnikov weights w_0 .. w_{n-1}");

  py::class_<SoeOperator>(
      m, "SoeOperator",
      "The fast fractional operator (fractional/soe_operator.hpp): the Grünwald–Letnikov sum with "
      "its tail as a sum of exponentials, O(log) cost per sample, within `tolerance` (relative) "
      "of the full memory for up to max_history samples.")
      .def(py::init([](double order, double sample_time, double tolerance,
                       std::size_t max_history, std::size_t exact_terms, bool caputo) {
             SoeParams p;
             p.order = order;
             p.sample_time = sample_time;
             p.tolerance = tolerance;
             p.max_history = max_history;
             p.exact_terms = exact_terms;
             p.caputo = caputo;
             auto s = std::make_unique<SoeOperator>();
             check(s->configure(p));
             return s;
           }),
           py::arg("order") = 0.5, py::arg("sample_time") = 2e-3, py::arg("tolerance") = 1e-6,
           py::arg("max_history") = 1'000'000, py::arg("exact_terms") = 8,
           py::arg("caputo") = false)
      .def("reset", &SoeOperator::reset, py::arg("initial_value") = 0.0)
      .def("update", &SoeOperator::update, py::arg("sample"), "update(x) -> value")
      .def("peek", &SoeOperator::peek, py::arg("sample"))
      .def("apply", [](SoeOperator& s, py::object x) { return apply_each(s, x); }, py::arg("x"),
           "apply(x) -> array: update() on every sample of x, the values")
      .def_property_readonly("value", &SoeOperator::value)
      .def_property_readonly("status", &SoeOperator::status)
      .def_property_readonly("num_exponentials", &SoeOperator::num_exponentials)
      .def_property_readonly("error_bound", &SoeOperator::error_bound)
      .def_property_readonly("steps", &SoeOperator::steps);

  // ---- trajectories --------------------------------------------------------------------------
  py::class_<Trajectory>(
      m, "Trajectory",
      "A reference trajectory (sim/trajectory.hpp). Trajectory(node, q0) builds one from its "
      "dict as a scenario's trajectory: key, with the same validation; q0 is the start of "
      "point-to-point motions.")
      .def(py::init([](py::dict node, py::object q0) {
             const Vector start = to_vector(q0, "q0");
             if (start.size() < 1) throw py::value_error("q0: expected at least one joint");
             const app::YamlNode n(to_yaml(node, "trajectory"), "", "<trajectory dict>");
             auto t = app::make_trajectory(n, start);
             n.reject_unknown_keys();
             return t;
           }),
           py::arg("node"), py::arg("q0"))
      .def_property_readonly("dof", &Trajectory::dof)
      .def_property_readonly("duration", &Trajectory::duration)
      .def(
          "evaluate",
          [](const Trajectory& t, double time) {
            Reference r(t.dof());
            t.evaluate(time, r);
            return r;
          },
          py::arg("t"), "evaluate(t) -> Reference")
      .def(
          "sample",
          [](const Trajectory& t, py::object times) {
            const Vector ts = to_vector(times, "t");
            const py::ssize_t N = ts.size(), n = t.dof();
            py::array_t<double> q({N, n}), qd({N, n}), qdd({N, n}), qddd({N, n});
            auto wq = q.mutable_unchecked<2>(), wd = qd.mutable_unchecked<2>(),
                 wdd = qdd.mutable_unchecked<2>(), wddd = qddd.mutable_unchecked<2>();
            Reference r(n);
            for (py::ssize_t k = 0; k < N; ++k) {
              t.evaluate(ts[k], r);
              for (py::ssize_t i = 0; i < n; ++i) {
                wq(k, i) = r.q[i];
                wd(k, i) = r.qdot[i];
                wdd(k, i) = r.qddot[i];
                wddd(k, i) = r.qdddot[i];
              }
            }
            return py::make_tuple(q, qd, qdd, qddd);
          },
          py::arg("t"),
          "sample(t) -> (q, qdot, qddot, qdddot): each (len(t), dof), at every time of t");
  m.def(
      "trajectory_types",
      [] {
        py::list out;
        for (const auto& t : app::trajectory_types())
          out.append(py::make_tuple(t.type, t.description));
        return out;
      },
      "trajectory_types() -> list of (type, description)");
  m.def(
      "plant_types",
      [] {
        py::list out;
        for (const auto& p : app::registry().plants())
          out.append(py::make_tuple(p.type, p.description));
        return out;
      },
      "plant_types() -> list of (type, description)");
}

}  // namespace robosmc::python
