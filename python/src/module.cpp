// robosmc._core: the extension module of the robosmc package (python/robosmc/__init__.py).

#include "app/scenario/yaml_node.hpp"
#include "python/src/bindings.hpp"
#include "robosmc/core/status.hpp"
#include "robosmc/version.hpp"  // kVersion

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  using namespace robosmc;
  m.doc() = "robosmc's C++ objects (the library and the app's scenario, registry and campaign "
            "code); import robosmc, not this module";

  // ValidationError: a library parameter check (a MaybeError's message: value, index, rule);
  // ScenarioError: the scenario and registry readers (file, key, rule), as the CLI prints them
  static py::exception<python::ValidationError> validation(m, "ValidationError", PyExc_ValueError);
  static py::exception<app::ScenarioError> scenario(m, "ScenarioError", validation.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const app::ScenarioError& e) {
      scenario(e.what());
    } catch (const python::ValidationError& e) {
      validation(e.what());
    }
  });

  py::enum_<Status>(m, "Status", "What an update() did (core/status.hpp), ordered by severity")
      .value("ok", Status::ok)
      .value("outside_layer", Status::outside_layer)
      .value("saturated", Status::saturated)
      .value("late_sample", Status::late_sample)
      .value("beyond_memory", Status::beyond_memory)
      .value("lipschitz_invalid", Status::lipschitz_invalid)
      .value("input_out_of_range", Status::input_out_of_range)
      .value("input_not_finite", Status::input_not_finite)
      .value("output_not_finite", Status::output_not_finite)
      .value("sample_time_repeated", Status::sample_time_repeated)
      .value("sample_time_backwards", Status::sample_time_backwards)
      .value("sample_time_not_finite", Status::sample_time_not_finite)
      .value("size_mismatch", Status::size_mismatch)
      .value("not_configured", Status::not_configured);

  python::bind_controllers(m);
  python::bind_estimators(m);
  python::bind_simulation(m);
  m.attr("__version__") = robosmc::kVersion;
}
