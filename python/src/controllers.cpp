// robosmc.Controller (the C++ interface, and its trampoline for laws written in Python),
// robosmc.Reference, make_controller (the registry's factories: the CLI's validation and
// messages) and the key tables of `robosmc list TYPE`.

#include <chrono>
#include <limits>
#include <sstream>

#include "app/papers/registry.hpp"
#include "app/scenario/key_table.hpp"
#include "app/scenario/yaml_node.hpp"
#include "python/src/bindings.hpp"
#include "robosmc/model/robot_model.hpp"

namespace robosmc::python {
namespace {

// q_d and its derivatives from a Reference, a sequence of 1 to 4 array-likes, or one array-like
// (q_d alone; the derivatives zero)
Reference to_reference(py::handle obj, Eigen::Index n) {
  if (py::isinstance<Reference>(obj)) {
    const Reference& r = obj.cast<const Reference&>();
    const char* names[] = {"ref.q", "ref.qdot", "ref.qddot", "ref.qdddot"};
    const Vector* parts[] = {&r.q, &r.qdot, &r.qddot, &r.qdddot};
    for (int i = 0; i < 4; ++i)
      if (parts[i]->size() != n)
        throw py::value_error(std::string(names[i]) + ": expected shape (" + std::to_string(n) +
                              ",), got (" + std::to_string(parts[i]->size()) + ",)");
    return r;
  }
  Reference r(n);
  if (py::isinstance<py::tuple>(obj) || py::isinstance<py::list>(obj)) {
    py::sequence s = py::reinterpret_borrow<py::sequence>(obj);
    // a list of numbers is q_d itself
    if (s.size() > 0 && !py::isinstance<py::float_>(s[0]) && !py::isinstance<py::int_>(s[0])) {
      if (s.size() > 4)
        throw py::value_error("ref: expected q_d and at most 3 derivatives, got " +
                              std::to_string(s.size()) + " arrays");
      Vector* parts[] = {&r.q, &r.qdot, &r.qddot, &r.qdddot};
      const char* names[] = {"ref[0] (q_d)", "ref[1] (qdot_d)", "ref[2] (qddot_d)",
                             "ref[3] (qdddot_d)"};
      for (std::size_t i = 0; i < s.size(); ++i) *parts[i] = to_vector(s[i], names[i], n);
      return r;
    }
  }
  r.q = to_vector(obj, "ref (q_d)", n);
  return r;
}

Vector optional_vector(const py::object& obj, const char* name, Eigen::Index n) {
  return obj.is_none() ? Vector::Zero(n) : to_vector(obj, name, n);
}

// The nominal model the factories get: from a robosmc.Model (cloned for each call) or a plant
// node (a dict, built by the registry's plant type, as a scenario's `model:` key is)
app::ControllerContext context_for(py::handle model, double sample_time,
                                   const std::string& base_dir, const std::string& file) {
  app::ControllerContext ctx;
  ctx.sample_time = sample_time;
  if (py::isinstance<RobotModel>(model)) {
    std::shared_ptr<RobotModel> proto = model.cast<const RobotModel&>().clone();
    ctx.dof = proto->dof();
    ctx.nominal_model = [proto] { return proto->clone(); };
    return ctx;
  }
  if (!py::isinstance<py::dict>(model))
    throw py::type_error("model: expected a robosmc.Model or a plant dict (e.g. {'type': "
                         "'planar_arm'}), got " +
                         std::string(py::str(py::type::of(model).attr("__name__"))));
  const app::YamlNode node(to_yaml(model, "model"), "model", file);
  const auto build = app::registry().plant_type(node).model;
  std::unique_ptr<RobotModel> probe = build(node, base_dir);
  node.reject_unknown_keys();
  ctx.dof = probe->dof();
  ctx.nominal_model = [node, base_dir, build] { return build(node, base_dir); };
  return ctx;
}

std::string controller_doc(const app::ControllerType& c) {
  std::ostringstream os;
  app::print_key_table(os, "controller " + c.type, c.description,
                       c.keys ? c.keys() : std::vector<app::KeyDoc>{});
  return os.str();
}

const app::ControllerType& controller_type(const std::string& type) {
  std::string known;
  for (const auto& c : app::registry().controllers()) {
    if (c.type == type) return c;
    known += (known.empty() ? "" : ", ") + c.type;
  }
  throw app::ScenarioError("no controller type '" + type + "' (known: " + known + ")");
}

}  // namespace

void PyController::setup(Eigen::Index dof, std::vector<std::string> signal_names,
                         std::string type_name) {
  if (dof < 1) throw py::value_error("dof = " + std::to_string(dof) + " must be >= 1");
  set_dof(dof, std::move(signal_names));
  type_name_ = std::move(type_name);
}

void PyController::keep(std::unique_ptr<py::error_already_set> error) const noexcept {
  if (!pending_) pending_ = std::move(error);  // the first one: what went wrong first
}

void PyController::raise_pending() {
  if (!pending_) return;
  std::unique_ptr<py::error_already_set> e = std::move(pending_);
  throw py::error_already_set(*e);
}

void PyController::do_reset(const JointState& x0, double t0) noexcept {
  py::gil_scoped_acquire gil;
  try {
    py::function f = py::get_override(static_cast<const Controller*>(this), "do_reset");
    if (f) f(to_array(x0.q), to_array(x0.qdot), t0);
  } catch (py::error_already_set& e) {
    keep(std::make_unique<py::error_already_set>(std::move(e)));
  } catch (const std::exception& e) {
    py::value_error(std::string("do_reset: ") + e.what()).set_error();
    keep(std::make_unique<py::error_already_set>());
  }
}

Status PyController::compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (pending_) {  // the Python law raised: hold the last command for the rest of the run
    tau.setConstant(nan);
    return Status::ok;
  }
  py::gil_scoped_acquire gil;
  try {
    py::function f = py::get_override(static_cast<const Controller*>(this), "compute");
    if (!f) throw py::type_error("a robosmc.Controller subclass must define compute(t, q, qdot, ref)");
    py::object r = f(in.t, to_array(in.measured.q), to_array(in.measured.qdot),
                     py::cast(in.reference));
    Status status = Status::ok;
    py::object t = r;
    if (py::isinstance<py::tuple>(r) && py::len(r) == 2) {
      py::tuple pair = r;
      t = pair[0];
      if (!py::isinstance<Status>(pair[1]))
        throw py::type_error("compute(): the second value of (tau, status) must be a "
                             "robosmc.Status, got " +
                             std::string(py::str(py::type::of(pair[1]).attr("__name__"))));
      status = pair[1].cast<Status>();
    }
    tau = to_vector(t, "compute()'s tau", dof());
    return status;
  } catch (py::error_already_set& e) {
    keep(std::make_unique<py::error_already_set>(std::move(e)));
  } catch (const py::builtin_exception& e) {
    e.set_error();
    keep(std::make_unique<py::error_already_set>());
  } catch (const std::exception& e) {
    py::value_error(std::string("compute: ") + e.what()).set_error();
    keep(std::make_unique<py::error_already_set>());
  }
  tau.setConstant(nan);
  return Status::ok;
}

void PyController::signals(Eigen::Ref<Vector> out) const noexcept {
  out.setZero();
  if (signal_names().empty() || pending_) return;
  py::gil_scoped_acquire gil;
  try {
    py::function f = py::get_override(static_cast<const Controller*>(this), "signals");
    if (f) out = to_vector(f(), "signals()", static_cast<Eigen::Index>(signal_names().size()));
  } catch (py::error_already_set& e) {
    keep(std::make_unique<py::error_already_set>(std::move(e)));
  } catch (const py::builtin_exception& e) {
    e.set_error();
    keep(std::make_unique<py::error_already_set>());
  } catch (const std::exception& e) {
    py::value_error(std::string("signals: ") + e.what()).set_error();
    keep(std::make_unique<py::error_already_set>());
  }
}

void raise_pending(Controller& controller) {
  if (auto* p = dynamic_cast<PyController*>(&controller)) p->raise_pending();
}

void bind_controllers(py::module_& m) {
  py::class_<Reference>(m, "Reference",
                        "The desired motion at one instant: q (q_d) [rad], qdot [rad/s], qddot "
                        "[rad/s^2], qdddot [rad/s^3], each of shape (dof,). The attributes are "
                        "copies; assign a whole array to change one.")
      .def(py::init([](py::object q, py::object qdot, py::object qddot, py::object qdddot) {
             Reference r;
             r.q = to_vector(q, "q");
             const Eigen::Index n = r.q.size();
             r.qdot = optional_vector(qdot, "qdot", n);
             r.qddot = optional_vector(qddot, "qddot", n);
             r.qdddot = optional_vector(qdddot, "qdddot", n);
             return r;
           }),
           py::arg("q"), py::arg("qdot") = py::none(), py::arg("qddot") = py::none(),
           py::arg("qdddot") = py::none(),
           "Reference(q, qdot=None, qddot=None, qdddot=None): a missing derivative is zero")
      .def_property(
          "q", [](const Reference& r) { return to_array(r.q); },
          [](Reference& r, py::object v) { r.q = to_vector(v, "q", r.q.size()); })
      .def_property(
          "qdot", [](const Reference& r) { return to_array(r.qdot); },
          [](Reference& r, py::object v) { r.qdot = to_vector(v, "qdot", r.q.size()); })
      .def_property(
          "qddot", [](const Reference& r) { return to_array(r.qddot); },
          [](Reference& r, py::object v) { r.qddot = to_vector(v, "qddot", r.q.size()); })
      .def_property(
          "qdddot", [](const Reference& r) { return to_array(r.qdddot); },
          [](Reference& r, py::object v) { r.qdddot = to_vector(v, "qdddot", r.q.size()); })
      .def_property_readonly("dof", &Reference::dof)
      .def("__repr__", [](const Reference& r) {
        return "Reference(dof=" + std::to_string(r.dof()) + ")";
      });

  py::class_<Controller, PyController>(
      m, "Controller",
      "A robosmc controller: the C++ interface (control/controller.hpp). Built ones come from "
      "make_controller(), the named classes (robosmc.Pd, robosmc.FfotsmcSpo, ...) or a "
      "scenario's controllers.\n\n"
      "Subclass it to write a control law in Python: call Controller.__init__(self, dof, "
      "signal_names=[], type='python') and define compute(self, t, q, qdot, ref) returning tau "
      "(shape (dof,)) or (tau, robosmc.Status); optionally do_reset(self, q0, qdot0, t0) and "
      "signals(self) (values of signal_names). Such a controller runs in the C++ simulator "
      "(robosmc.run(scenario, controller)) but is not real-time: each update takes the GIL and "
      "calls the interpreter. An exception it raises is re-raised when the call returns (the "
      "command is held from then on).")
      .def(py::init([](Eigen::Index dof, std::vector<std::string> signal_names,
                       std::string type_name) {
             auto c = std::make_unique<PyController>();
             c->setup(dof, std::move(signal_names), std::move(type_name));
             return c;
           }),
           py::arg("dof"), py::arg("signal_names") = std::vector<std::string>{},
           py::arg("type") = "python")
      .def_property_readonly("type", [](const Controller& c) { return std::string(c.type()); })
      .def_property_readonly("dof", &Controller::dof)
      .def_property_readonly("configured", &Controller::configured)
      .def_property_readonly("signal_names", &Controller::signal_names,
                             "Names of signals(), fixed at construction")
      .def(
          "reset",
          [](Controller& c, py::object q0, py::object qdot0, double t0) {
            JointState x0(c.dof());
            x0.q = to_vector(q0, "q0", c.dof());
            x0.qdot = optional_vector(qdot0, "qdot0", c.dof());
            c.reset(x0, t0);
            raise_pending(c);
          },
          py::arg("q0"), py::arg("qdot0") = py::none(), py::arg("t0") = 0.0,
          "reset(q0, qdot0=None, t0=0.0): starts a run from state (q0 [rad], qdot0 [rad/s]) at "
          "t0 [s]")
      .def(
          "update",
          [](Controller& c, double t, py::object q, py::object qdot, py::object ref) {
            if (!c.configured()) throw py::value_error("update: the controller is not configured");
            const Eigen::Index n = c.dof();
            JointState y(n);
            y.q = to_vector(q, "q", n);
            y.qdot = to_vector(qdot, "qdot", n);
            // a robosmc.Reference is used in place (checked), anything else converted
            Reference converted;
            const Reference* r = &converted;
            if (py::isinstance<Reference>(ref)) {
              r = &ref.cast<const Reference&>();
              if (r->q.size() != n || r->qdot.size() != n || r->qddot.size() != n ||
                  r->qdddot.size() != n)
                converted = to_reference(ref, n);  // throws naming the part of the wrong size
            } else {
              converted = to_reference(ref, n);
            }
            py::array_t<double> tau(n);
            Eigen::Map<Vector> out(tau.mutable_data(), n);
            const Status st = c.update({t, y, *r}, out);
            raise_pending(c);
            return py::make_tuple(tau, st);
          },
          py::arg("t"), py::arg("q"), py::arg("qdot"), py::arg("ref"),
          "update(t, q, qdot, ref) -> (tau, status): one control sample at t [s] from the "
          "measured q [rad], qdot [rad/s] (shape (dof,)) and the reference: a robosmc.Reference, "
          "a sequence (q_d, qdot_d, qddot_d, qdddot_d) (trailing ones may be left out: zero) or "
          "q_d alone. tau [N m], shape (dof,); status: robosmc.Status")
      .def(
          "signals",
          [](const Controller& c) {
            py::array_t<double> out(static_cast<py::ssize_t>(c.signal_names().size()));
            Eigen::Map<Vector> v(out.mutable_data(), out.size());
            c.signals(v);
            return out;
          },
          "signals() -> array: the current values of signal_names")
      .def("__repr__", [](const Controller& c) {
        return "<robosmc.Controller type='" + std::string(c.type()) + "' dof=" +
               std::to_string(c.dof()) + ">";
      });

  m.def(
      "make_controller",
      [](const std::string& type, py::object params, py::object model, double sample_time,
         py::object base_dir) {
        const app::ControllerType& ct = controller_type(type);
        YAML::Node node = params.is_none() ? YAML::Node(YAML::NodeType::Map)
                                           : to_yaml(params, "params");
        if (!node.IsMap()) throw py::type_error("params: expected a dict of the type's keys");
        if (node["type"] && node["type"].as<std::string>() != ct.type)
          throw py::value_error("params: type '" + node["type"].as<std::string>() +
                                "' is not '" + ct.type + "'");
        node["type"] = ct.type;
        const std::string dir = base_dir.is_none() ? "" : to_path(base_dir);
        const std::string file = ct.type + " parameters";
        // the controller's own `model:` key, as in a scenario, wins over `model`
        py::object nominal = model;
        if (node["model"]) nominal = py::reinterpret_borrow<py::dict>(params)["model"];
        if (nominal.is_none())
          throw py::value_error("model: the controller's nominal model is needed (a "
                                "robosmc.Model or a plant dict)");
        app::ControllerContext ctx = context_for(nominal, sample_time, dir, file);
        const app::YamlNode spec(node, "", file);
        return app::registry().make_controller(spec, ctx);
      },
      py::arg("type"), py::arg("params") = py::none(), py::kw_only(), py::arg("model") = py::none(),
      py::arg("sample_time") = 1e-3, py::arg("base_dir") = py::none(),
      "make_controller(type, params=None, *, model, sample_time=1e-3, base_dir=None) -> "
      "Controller\n\nBuilds a controller of a registered type (robosmc.controller_types()) "
      "from its keys, as a scenario's controllers: entry would: the same factory, validation "
      "and messages (robosmc.ScenarioError, a ValueError, naming the key, index and rule). "
      "`model` is the nominal model: a robosmc.Model (copied) or a plant dict; `sample_time` "
      "[s] the controller's period; `base_dir` anchors relative model files.");

  m.def(
      "time_update",
      [](Controller& c, double t, py::object q, py::object qdot, py::object ref, long calls) {
        if (!c.configured()) throw py::value_error("time_update: the controller is not configured");
        if (calls < 1) throw py::value_error("calls = " + std::to_string(calls) + " must be >= 1");
        const Eigen::Index n = c.dof();
        JointState y(n);
        y.q = to_vector(q, "q", n);
        y.qdot = to_vector(qdot, "qdot", n);
        const Reference r = to_reference(ref, n);
        Vector tau(n);
        Status worst_status = Status::ok;
        std::chrono::steady_clock::duration elapsed{};
        {
          py::gil_scoped_release release;  // a Python controller takes it back in compute()
          const auto start = std::chrono::steady_clock::now();
          // the sample times increase (a repeated one would only time the guard that holds it):
          // 1 µs apart, after t and after the controller's last sample
          const double last = c.last_sample_time();
          const double t0 = last >= t ? last : t;
          for (long k = 0; k < calls; ++k)
            worst_status = worst(
                worst_status, c.update({t0 + 1e-6 * static_cast<double>(k + 1), y, r}, tau));
          elapsed = std::chrono::steady_clock::now() - start;
        }
        raise_pending(c);
        const double ns = static_cast<double>(
            std::chrono::duration_cast<std::chrono::nanoseconds>(elapsed).count());
        return py::make_tuple(ns / static_cast<double>(calls), worst_status);
      },
      py::arg("controller"), py::arg("t"), py::arg("q"), py::arg("qdot"), py::arg("ref"),
      py::arg("calls") = 100000,
      "time_update(controller, t, q, qdot, ref, calls=100000) -> (ns per call, worst status): "
      "`calls` updates with the same inputs at increasing times (1 us apart, after t and after the "
      "controller's last sample time), timed in C++ (steady_clock) around the loop: the "
      "cost of the C++ call itself, without Python (examples/python/update_overhead.py)");

  m.def(
      "controller_types",
      [] {
        py::list out;
        for (const auto& c : app::registry().controllers()) {
          py::list keys;
          for (const auto& k : c.keys ? c.keys() : std::vector<app::KeyDoc>{})
            keys.append(py::dict(py::arg("name") = k.name, py::arg("default") = k.value,
                                 py::arg("unit") = k.unit, py::arg("rule") = k.rule,
                                 py::arg("per_joint") = k.per_joint));
          out.append(py::dict(py::arg("type") = c.type, py::arg("description") = c.description,
                              py::arg("keys") = keys, py::arg("table") = controller_doc(c)));
        }
        return out;
      },
      "controller_types() -> list of dict: every controller type robosmc knows (type, "
      "description, keys with default, unit, rule and per_joint, and `table`: the key table "
      "as `robosmc list TYPE` prints it)");
  m.def(
      "key_table", [](const std::string& type) { return controller_doc(controller_type(type)); },
      py::arg("type"), "key_table(type) -> str: the key table `robosmc list TYPE` prints");
}

}  // namespace robosmc::python
