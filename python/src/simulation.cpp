// robosmc.Scenario (the app's scenario loader: file or dict, the CLI's validation), robosmc.run
// (the app's run_controllers, or one controller on a scenario's simulator), robosmc.Result (the
// time series as numpy views over the run's log, kept alive by the result), the metrics, and
// robosmc.campaign (the app's run_campaign), robosmc.tune (the app's run_tune).

#include <mutex>
#include <sstream>

#include "app/campaign/run_campaign.hpp"
#include "app/tune/tuner.hpp"
#include "app/output/run_scenario.hpp"
#include "app/papers/registry.hpp"
#include "app/scenario/bundled_data.hpp"
#include "app/scenario/scenario.hpp"
#include "python/src/bindings.hpp"
#include "robosmc/sim/metrics.hpp"

namespace robosmc::python {
namespace {

struct PyScenario {
  app::Scenario sc;
  std::mutex running;  // one run at a time: the simulator and the models are not shared
};

struct PyResult {
  std::string controller;
  std::string scenario;
  double sample_time = 0.0;
  Eigen::Index dof = 0;
  Eigen::Index signals = 0;  // the controller's signals and truth signals
  bool has_task = false;
  RunResult result;
};

PyResult make_result(std::string controller, const PyScenario& s, RunResult r) {
  PyResult out;
  out.controller = std::move(controller);
  out.scenario = s.sc.name;
  out.sample_time = s.sc.simulator.params().sample_time;
  out.dof = s.sc.dof;
  out.result = std::move(r);
  const auto cols = static_cast<Eigen::Index>(out.result.log.columns.size());
  out.has_task = out.result.log.column("ee_err_x").has_value();
  out.signals = std::max<Eigen::Index>(0, cols - 1 - 4 * out.dof - (out.has_task ? 3 : 0));
  return out;
}

// A read-only view of `count` columns of the log from column `first`, `step` columns apart,
// shape (N, count) (or (N,) with count 0), whose base is the result object `self`
py::array log_view(py::object self, Eigen::Index first, Eigen::Index count, Eigen::Index step,
                   bool flat = false) {
  const PyResult& r = self.cast<const PyResult&>();
  const Matrix& data = r.result.log.data;
  const py::ssize_t N = data.rows();
  const double* base = data.size() ? data.data() + first * N : nullptr;
  const auto d = static_cast<py::ssize_t>(sizeof(double));
  py::array a;
  if (base == nullptr) {  // no samples: an empty array (numpy would allocate for a null pointer)
    if (flat)
      a = py::array_t<double>(py::ssize_t{0});
    else
      a = py::array_t<double>(std::vector<py::ssize_t>{0, py::ssize_t(count)});
  } else if (flat) {
    a = py::array(py::dtype::of<double>(), {N}, {d}, base, self);
  } else {
    a = py::array(py::dtype::of<double>(), {N, py::ssize_t(count)}, {d, d * N * step}, base, self);
  }
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

py::dict metrics_dict(const Metrics& m) {
  py::dict d;
  d["mae"] = to_array(m.mae);
  d["rms_norm"] = m.rms_norm;
  d["max_abs"] = to_array(m.max_abs);
  d["final_abs"] = to_array(m.final_abs);
  d["settling_time"] = to_array(m.settling_time);
  d["chattering"] = to_array(m.chattering);
  d["control_energy"] = m.control_energy;
  if (m.mae_task) d["mae_task"] = to_array(Vector(*m.mae_task));
  d["samples"] = m.samples;
  d["invalid_samples"] = m.invalid_samples;
  return d;
}

// "<dict>: line 3: controllers[0]: ..." -> "<dict>: controllers[0]: ...": the line would be one of
// the YAML the dict was written as, not the caller's
std::string without_line(const std::string& message, const std::string& file) {
  const std::string prefix = file + ": line ";
  if (message.rfind(prefix, 0) != 0) return message;
  const std::size_t end = message.find(": ", prefix.size());
  return end == std::string::npos ? message : file + ": " + message.substr(end + 2);
}

std::unique_ptr<PyScenario> load(py::object source, const std::vector<std::string>& overrides,
                                 const std::vector<std::string>& controllers,
                                 py::object base_dir) {
  app::LoadOptions options;
  options.overrides = overrides;
  options.controllers = controllers;
  auto s = std::make_unique<PyScenario>();
  if (py::isinstance<py::dict>(source)) {
    YAML::Emitter out;
    out << to_yaml(source, "scenario");
    // the name in messages, and (its folder) what relative model files are read against
    const std::string file =
        base_dir.is_none() ? "<scenario dict>" : to_path(base_dir) + "/<scenario dict>";
    try {
      s->sc = app::load_scenario_text(out.c_str(), file, app::registry(), options);
    } catch (const app::ScenarioError& e) {
      throw app::ScenarioError(without_line(e.what(), file));
    }
  } else {
    if (!base_dir.is_none()) throw py::value_error("base_dir: only for a scenario dict");
    s->sc = app::load_scenario(to_path(source), app::registry(), options);
  }
  return s;
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<PyScenario>(
      m, "Scenario",
      "A loaded scenario (app/scenario/scenario.hpp; keys: docs/scenarios.md): a plant, a "
      "trajectory, the sampled-data conditions and the controllers, built and validated by the "
      "same loader as `robosmc run`. Scenario(source, overrides=(), controllers=(), "
      "base_dir=None): source is a file path or a dict of the same keys (base_dir anchors its "
      "relative files); overrides are `--set key=value` strings; controllers selects by name. A "
      "bad value raises robosmc.ScenarioError (a ValueError) with the CLI's message.")
      .def(py::init(&load), py::arg("source"), py::arg("overrides") = std::vector<std::string>{},
           py::arg("controllers") = std::vector<std::string>{}, py::arg("base_dir") = py::none())
      .def_property_readonly("name", [](const PyScenario& s) { return s.sc.name; })
      .def_property_readonly("description", [](const PyScenario& s) { return s.sc.description; })
      .def_property_readonly("file", [](const PyScenario& s) { return s.sc.file; })
      .def_property_readonly("text", [](const PyScenario& s) { return s.sc.text; },
                             "the scenario as YAML (a dict: as it was written for the loader)")
      .def_property_readonly("plant", [](const PyScenario& s) { return s.sc.plant; })
      .def_property_readonly("plant_name", [](const PyScenario& s) { return s.sc.plant_name; })
      .def_property_readonly("dof", [](const PyScenario& s) { return s.sc.dof; })
      .def_property_readonly("sample_time",
                             [](const PyScenario& s) { return s.sc.simulator.params().sample_time; })
      .def_property_readonly("duration",
                             [](const PyScenario& s) { return s.sc.simulator.params().duration; })
      .def_property_readonly("samples",
                             [](const PyScenario& s) { return s.sc.simulator.params().samples(); })
      .def_property_readonly("seed", [](const PyScenario& s) { return s.sc.simulator.params().seed; })
      .def_property_readonly("controller_names",
                             [](const PyScenario& s) {
                               std::vector<std::string> names;
                               for (const auto& c : s.sc.controllers) names.push_back(c.name);
                               return names;
                             })
      .def(
          "controller",
          [](PyScenario& s, const std::string& name) -> Controller& {
            for (auto& c : s.sc.controllers)
              if (c.name == name) return *c.controller;
            throw py::key_error("no controller '" + name + "' in scenario " + s.sc.name);
          },
          py::arg("name"), py::return_value_policy::reference_internal,
          "the scenario's controller of that name (kept alive by the scenario)")
      .def(
          "model",
          [](PyScenario& s) { return s.sc.simulator.plant().model().clone(); },
          "a copy of the plant's model")
      .def("__repr__", [](const PyScenario& s) {
        return "<robosmc.Scenario '" + s.sc.name + "' plant=" + s.sc.plant_name +
               " controllers=" + std::to_string(s.sc.controllers.size()) + ">";
      });

  py::class_<PyResult>(
      m, "Result",
      "One controller's run. The time series are read-only numpy views over the run's log (no "
      "copy) that keep the result alive: t (N,), q, q_d, e (= q_d - q), tau (N, dof), signals "
      "(N, len(signal_names)), ee_error (N, 3) with an end effector, data (N, columns). "
      "metrics: the summary.json metrics (dict); status 'ok' or 'diverged'.")
      .def_readonly("controller", &PyResult::controller)
      .def_readonly("scenario", &PyResult::scenario)
      .def_readonly("sample_time", &PyResult::sample_time)
      .def_readonly("dof", &PyResult::dof)
      .def_property_readonly("status",
                             [](const PyResult& r) { return std::string(to_string(r.result.status)); })
      .def_property_readonly("message", [](const PyResult& r) { return r.result.message; })
      .def_property_readonly("samples", [](const PyResult& r) { return r.result.log.data.rows(); })
      .def_property_readonly("columns", [](const PyResult& r) { return r.result.log.columns; })
      .def_property_readonly("signal_names",
                             [](const PyResult& r) {
                               const auto& c = r.result.log.columns;
                               const auto first = 1 + 4 * r.dof;
                               return std::vector<std::string>(c.begin() + first,
                                                               c.begin() + first + r.signals);
                             })
      .def_property_readonly("t", [](py::object self) { return log_view(self, 0, 1, 1, true); })
      .def_property_readonly("q", [](py::object self) {
        return log_view(self, 1, self.cast<const PyResult&>().dof, 4);
      })
      .def_property_readonly("q_d", [](py::object self) {
        return log_view(self, 2, self.cast<const PyResult&>().dof, 4);
      })
      .def_property_readonly("e", [](py::object self) {
        return log_view(self, 3, self.cast<const PyResult&>().dof, 4);
      })
      .def_property_readonly("tau", [](py::object self) {
        return log_view(self, 4, self.cast<const PyResult&>().dof, 4);
      })
      .def_property_readonly("signals", [](py::object self) {
        const PyResult& r = self.cast<const PyResult&>();
        return log_view(self, 1 + 4 * r.dof, r.signals, 1);
      })
      .def_property_readonly("ee_error", [](py::object self) -> py::object {
        const PyResult& r = self.cast<const PyResult&>();
        if (!r.has_task) return py::none();
        return log_view(self, 1 + 4 * r.dof + r.signals, 3, 1);
      })
      .def_property_readonly("data", [](py::object self) {
        const PyResult& r = self.cast<const PyResult&>();
        return log_view(self, 0, static_cast<Eigen::Index>(r.result.log.columns.size()), 1);
      })
      .def(
          "column",
          [](py::object self, const std::string& name) {
            const PyResult& r = self.cast<const PyResult&>();
            const auto c = r.result.log.column(name);
            if (!c) throw py::key_error("no column '" + name + "'");
            return log_view(self, *c, 1, 1, true);
          },
          py::arg("name"), "the column of that name (e.g. 'tau_1', 's_2'), a view (N,)")
      .def_property_readonly("metrics", [](const PyResult& r) { return metrics_dict(r.result.metrics); })
      .def_property_readonly("saturated_samples",
                             [](const PyResult& r) {
                               return std::vector<int>(r.result.saturated_samples.data(),
                                                       r.result.saturated_samples.data() +
                                                           r.result.saturated_samples.size());
                             })
      .def_property_readonly("input_not_finite",
                             [](const PyResult& r) { return r.result.input_not_finite; })
      .def_property_readonly("output_not_finite",
                             [](const PyResult& r) { return r.result.output_not_finite; })
      .def_property_readonly("faults_injected",
                             [](const PyResult& r) { return r.result.faults_injected; })
      .def("__repr__", [](const PyResult& r) {
        return "<robosmc.Result " + r.scenario + "/" + r.controller + " " +
               std::string(to_string(r.result.status)) + " samples=" +
               std::to_string(r.result.log.data.rows()) + ">";
      });

  m.def(
      "run",
      [](PyScenario& s, Controller* controller) -> py::object {
        std::unique_lock lock(s.running, std::try_to_lock);
        if (!lock.owns_lock())
          throw py::value_error("scenario " + s.sc.name + " is running in another thread; load "
                                "one Scenario per thread");
        if (controller == nullptr) {
          app::ScenarioRuns runs;
          {
            py::gil_scoped_release release;
            runs = app::run_controllers(s.sc, nullptr, true);
          }
          py::dict out;
          for (std::size_t i = 0; i < runs.runs.size(); ++i) {
            raise_pending(*s.sc.controllers[i].controller);
            auto& r = runs.runs[i];
            out[py::str(r.controller)] =
                py::cast(make_result(r.controller, s, std::move(r.result)));
          }
          return out;
        }
        if (!controller->configured())
          throw py::value_error("controller: not configured");
        if (controller->dof() != s.sc.dof)
          throw py::value_error("controller: dof " + std::to_string(controller->dof()) +
                                " is not the scenario's " + std::to_string(s.sc.dof));
        RunResult r;
        {
          py::gil_scoped_release release;
          r = s.sc.simulator.run(*controller);
        }
        raise_pending(*controller);
        return py::cast(make_result(std::string(controller->type()), s, std::move(r)));
      },
      py::arg("scenario"), py::arg("controller") = py::none(),
      "run(scenario, controller=None) -> dict[str, Result] | Result\n\nWithout a controller: "
      "every controller of the scenario, in order, as `robosmc run` runs them (the same bits), "
      "as {name: Result}. With one (a built controller or a Python robosmc.Controller "
      "subclass): that controller on the scenario's plant, trajectory and conditions. The GIL is "
      "released while the C++ loop runs (a Python controller takes it at each update).");

  m.def(
      "compute_metrics",
      [](py::object t, py::object e, py::object tau, double sample_time, py::object task_error,
         double settling_band) {
        const Vector tv = to_vector(t, "t");
        const Matrix em = to_matrix(e, "e", tv.size());
        const Matrix taum = to_matrix(tau, "tau", tv.size(), em.cols());
        Matrix task;
        if (!task_error.is_none()) task = to_matrix(task_error, "task_error", tv.size(), 3);
        MetricsOptions o;
        o.settling_band = settling_band;
        Metrics out;
        check(compute_metrics(tv, em, taum, sample_time, out, task_error.is_none() ? nullptr : &task, o));
        return metrics_dict(out);
      },
      py::arg("t"), py::arg("e"), py::arg("tau"), py::arg("sample_time"),
      py::arg("task_error") = py::none(), py::arg("settling_band") = 1e-3,
      "compute_metrics(t, e, tau, sample_time, task_error=None, settling_band=1e-3) -> dict: "
      "the run metrics (sim/metrics.hpp) of whole arrays: t (N,), e and tau (N, dof) [rad, N m], "
      "task_error (N, 3) [m]");

  m.def(
      "campaign",
      [](py::object file, py::object out_dir, int jobs, std::uint64_t draws, bool resume) {
        app::CampaignOptions o;
        o.file = to_path(file);
        o.out_dir = to_path(out_dir);
        o.jobs = jobs;
        o.draws = draws;
        o.resume = resume;
        o.quiet = true;
        std::ostringstream out, err;
        int status = 0;
        {
          py::gil_scoped_release release;
          status = app::run_campaign(app::registry(), o, out, err);
        }
        std::string message = err.str();
        while (!message.empty() && message.back() == '\n') message.pop_back();
        // the CLI's message without its "robosmc: " (as the loader's, which has none)
        if (message.rfind("robosmc: ", 0) == 0) message.erase(0, 9);
        if (status == 2) throw app::ScenarioError(message);
        if (status != 0) throw std::runtime_error(message.empty() ? "campaign failed" : message);
        return o.out_dir + "/summary.json";
      },
      py::arg("file"), py::arg("out_dir"), py::kw_only(), py::arg("jobs") = 1,
      py::arg("draws") = 0, py::arg("resume") = false,
      "campaign(file, out_dir, *, jobs=1, draws=0, resume=False) -> str: `robosmc campaign "
      "FILE --out OUT_DIR` (docs/campaigns.md); returns the path of its summary.json. The GIL "
      "is released while it runs.");

  m.def(
      "tune",
      [](py::object scenario, const std::string& controller, std::uint64_t budget,
         py::object out_dir, py::object objective, int jobs, std::uint64_t seed, bool resume) {
        app::TuneOptions o;
        o.scenario = to_path(scenario);
        o.controller = controller;
        o.budget = budget;
        o.out_dir = to_path(out_dir);
        o.objective = objective.is_none() ? std::string() : to_path(objective);
        o.jobs = jobs;
        o.seed = seed;
        o.resume = resume;
        o.quiet = true;
        std::ostringstream out, err;
        int status = 0;
        {
          py::gil_scoped_release release;
          status = app::run_tune(app::registry(), o, out, err);
        }
        std::string message = err.str();
        while (!message.empty() && message.back() == '\n') message.pop_back();
        if (message.rfind("robosmc tune: ", 0) == 0) message.erase(0, 14);
        if (status == 2) throw app::ScenarioError(message);
        if (status != 0) throw std::runtime_error(message.empty() ? "tune failed" : message);
        return o.out_dir + "/tune.json";
      },
      py::arg("scenario"), py::arg("controller"), py::arg("budget"), py::arg("out_dir"),
      py::kw_only(), py::arg("objective") = py::none(), py::arg("jobs") = 1,
      py::arg("seed") = 1, py::arg("resume") = false,
      "tune(scenario, controller, budget, out_dir, *, objective=None, jobs=1, seed=1, "
      "resume=False) -> str: `robosmc tune SCENARIO --controller NAME --budget N --out OUT_DIR` "
      "(docs/tuning.md); returns the path of its tune.json. The GIL is released while it runs.");

  m.def(
      "bundled_path", [](const std::string& relative) { return app::bundled_path(relative); },
      py::arg("relative") = "",
      "bundled_path(relative='') -> str: a file of robosmc's bundled data (scenarios/, "
      "robots/), as the CLI finds it");
}

}  // namespace robosmc::python
