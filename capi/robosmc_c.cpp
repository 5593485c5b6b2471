// The C API (include/robosmc/c/robosmc.h): a scenario's controller behind an opaque handle. Every
// entry point catches everything; errors become a result code and a message kept in the handle
// (or per thread when there is no handle).
#include "robosmc/c/robosmc.h"

#include <exception>
#include <memory>
#include <new>
#include <string>

#include "app/papers/registry.hpp"
#include "app/scenario/scenario.hpp"
#include "robosmc/control/controller.hpp"
#include "robosmc/control/switching.hpp"
#include "robosmc/core/status.hpp"

struct robosmc_controller {
  robosmc::app::Scenario scenario;  // owns the controller (and the plant its model came from)
  robosmc::Controller* controller = nullptr;
  std::string name;
  robosmc::JointState measured;
  robosmc::Reference reference;
  robosmc::Vector tau;
  mutable robosmc::Vector signals;  // scratch for robosmc_signals on a const handle
  robosmc::Status status = robosmc::Status::ok;
  mutable std::string last_error;
};

namespace {

// the statuses cross as their values: every value as core/status.hpp numbers it (a new Status
// fails to compile here until robosmc.h has it)
static_assert(ROBOSMC_STATUS_OK == static_cast<int>(robosmc::Status::ok));
static_assert(ROBOSMC_STATUS_OUTSIDE_LAYER == static_cast<int>(robosmc::Status::outside_layer));
static_assert(ROBOSMC_STATUS_SATURATED == static_cast<int>(robosmc::Status::saturated));
static_assert(ROBOSMC_STATUS_LATE_SAMPLE == static_cast<int>(robosmc::Status::late_sample));
static_assert(ROBOSMC_STATUS_BEYOND_MEMORY == static_cast<int>(robosmc::Status::beyond_memory));
static_assert(ROBOSMC_STATUS_LIPSCHITZ_INVALID == static_cast<int>(robosmc::Status::lipschitz_invalid));
static_assert(ROBOSMC_STATUS_INPUT_OUT_OF_RANGE == static_cast<int>(robosmc::Status::input_out_of_range));
static_assert(ROBOSMC_STATUS_INPUT_NOT_FINITE == static_cast<int>(robosmc::Status::input_not_finite));
static_assert(ROBOSMC_STATUS_OUTPUT_NOT_FINITE == static_cast<int>(robosmc::Status::output_not_finite));
static_assert(ROBOSMC_STATUS_SAMPLE_TIME_REPEATED == static_cast<int>(robosmc::Status::sample_time_repeated));
static_assert(ROBOSMC_STATUS_SAMPLE_TIME_BACKWARDS == static_cast<int>(robosmc::Status::sample_time_backwards));
static_assert(ROBOSMC_STATUS_SAMPLE_TIME_NOT_FINITE == static_cast<int>(robosmc::Status::sample_time_not_finite));
static_assert(ROBOSMC_STATUS_SIZE_MISMATCH == static_cast<int>(robosmc::Status::size_mismatch));
static_assert(ROBOSMC_STATUS_NOT_CONFIGURED == static_cast<int>(robosmc::Status::not_configured));
static_assert(ROBOSMC_STATUS_NOT_CONFIGURED + 1 == robosmc::kStatusCount);

thread_local std::string thread_error;

int fail(const robosmc_controller* handle, int result, const std::string& message) {
  try {
    (handle ? handle->last_error : thread_error) = message;
  } catch (...) {  // no memory for the message: the code still says what happened
  }
  return result;
}

int null_argument(const robosmc_controller* handle, const char* function, const char* argument) {
  return fail(handle, ROBOSMC_ERROR_NULL_ARGUMENT,
              std::string(function) + ": " + argument + " is NULL");
}

// what every entry point does with an exception: a code and its message, never a throw
int internal_error(const robosmc_controller* handle, const char* function) {
  try {
    throw;
  } catch (const std::bad_alloc&) {
    return fail(handle, ROBOSMC_ERROR_INTERNAL, std::string(function) + ": out of memory");
  } catch (const std::exception& e) {
    return fail(handle, ROBOSMC_ERROR_INTERNAL, std::string(function) + ": " + e.what());
  } catch (...) {
    return fail(handle, ROBOSMC_ERROR_INTERNAL, std::string(function) + ": unknown error");
  }
}

// the handle of the scenario's controller `name` (nullptr: the first)
int make_handle(robosmc::app::Scenario scenario, const char* name, const char* function,
                robosmc_controller** out) {
  auto handle = std::make_unique<robosmc_controller>();
  handle->scenario = std::move(scenario);
  auto& controllers = handle->scenario.controllers;
  for (auto& c : controllers)
    if (!name || c.name == name) {
      handle->controller = c.controller.get();
      handle->name = c.name;
      break;
    }
  if (!handle->controller) {
    std::string known;
    for (const auto& c : controllers) known += (known.empty() ? "" : ", ") + c.name;
    return fail(nullptr, ROBOSMC_ERROR_UNKNOWN_CONTROLLER,
                std::string(function) + ": " + handle->scenario.file + ": no controller named '" +
                    (name ? name : "") + "' (the scenario has: " + known + ")");
  }
  const Eigen::Index n = handle->controller->dof();
  handle->measured = robosmc::JointState(n);
  handle->reference = robosmc::Reference(n);
  handle->tau = robosmc::Vector::Zero(n);
  handle->signals =
      robosmc::Vector::Zero(static_cast<Eigen::Index>(handle->controller->signal_names().size()));
  // the scenario's guards and sample period, as `robosmc run` sets them
  if (auto err = handle->scenario.simulator.prepare(*handle->controller))
    return fail(nullptr, ROBOSMC_ERROR_BAD_SCENARIO, std::string(function) + ": " + err->message);
  handle->controller->reset(handle->scenario.simulator.initial_state(), 0.0);
  *out = handle.release();
  return ROBOSMC_OK;
}

template <class Load>
int create(const char* function, const char* source, const char* name, robosmc_controller** out,
           Load load) {
  if (!out) return null_argument(nullptr, function, "out");
  *out = nullptr;
  if (!source) return null_argument(nullptr, function, "the scenario");
  try {
    robosmc::app::Scenario scenario;
    try {
      scenario = load();
    } catch (const robosmc::app::ScenarioError& e) {
      return fail(nullptr, ROBOSMC_ERROR_BAD_SCENARIO, std::string(function) + ": " + e.what());
    }
    return make_handle(std::move(scenario), name, function, out);
  } catch (...) {
    return internal_error(nullptr, function);
  }
}

void copy_in(const double* values, robosmc::Vector& into) noexcept {
  into = Eigen::Map<const robosmc::Vector>(values, into.size());  // same size: no allocation
}

}  // namespace

extern "C" {

int robosmc_create_from_yaml(const char* yaml, const char* controller_name,
                             robosmc_controller** out) {
  return create("robosmc_create_from_yaml", yaml, controller_name, out, [&] {
    return robosmc::app::load_scenario_text(yaml, "(yaml string)", robosmc::app::registry());
  });
}

int robosmc_create_from_file(const char* path, const char* controller_name,
                             robosmc_controller** out) {
  return create("robosmc_create_from_file", path, controller_name, out,
                [&] { return robosmc::app::load_scenario(path, robosmc::app::registry()); });
}

void robosmc_destroy(robosmc_controller* controller) {
  try {
    delete controller;
  } catch (...) {  // a destructor that throws: nothing to report it to
  }
}

size_t robosmc_dof(const robosmc_controller* controller) {
  return controller ? static_cast<size_t>(controller->controller->dof()) : 0;
}

const char* robosmc_name(const robosmc_controller* controller) {
  return controller ? controller->name.c_str() : "";
}

double robosmc_sample_time(const robosmc_controller* controller) {
  return controller ? controller->scenario.simulator.params().sample_time : 0.0;
}

int robosmc_reset(robosmc_controller* controller, double t0, const double* q, const double* qdot,
                  size_t n) {
  try {
    if (!controller) return null_argument(nullptr, "robosmc_reset", "controller");
    if (!q && !qdot) {
      controller->controller->reset(controller->scenario.simulator.initial_state(), t0);
      controller->status = robosmc::Status::ok;
      return ROBOSMC_OK;
    }
    if (!q || !qdot) return null_argument(controller, "robosmc_reset", q ? "qdot" : "q");
    if (n != robosmc_dof(controller))
      return fail(controller, ROBOSMC_ERROR_SIZE_MISMATCH,
                  "robosmc_reset: n = " + std::to_string(n) + ", the controller has " +
                      std::to_string(robosmc_dof(controller)) + " joints");
    copy_in(q, controller->measured.q);
    copy_in(qdot, controller->measured.qdot);
    controller->controller->reset(controller->measured, t0);
    controller->status = robosmc::Status::ok;
    return ROBOSMC_OK;
  } catch (...) {  // only an error path's message can throw
    return internal_error(controller, "robosmc_reset");
  }
}

int robosmc_update(robosmc_controller* controller, double t, const double* q, const double* qdot,
                   const double* q_d, const double* qd_dot, const double* qd_ddot,
                   const double* qd_dddot, size_t n, double* tau) {
  try {
    constexpr const char* kFunction = "robosmc_update";
    if (!controller) return null_argument(nullptr, kFunction, "controller");
    const char* missing = !q          ? "q"
                          : !qdot     ? "qdot"
                          : !q_d      ? "q_d"
                          : !qd_dot   ? "qd_dot"
                          : !qd_ddot  ? "qd_ddot"
                          : !qd_dddot ? "qd_dddot"
                          : !tau      ? "tau"
                                      : nullptr;
    // the error paths build a message (they may allocate); the ok path does not
    if (missing) return null_argument(controller, kFunction, missing);
    if (n != robosmc_dof(controller))
      return fail(controller, ROBOSMC_ERROR_SIZE_MISMATCH,
                  std::string(kFunction) + ": n = " + std::to_string(n) + ", the controller has " +
                      std::to_string(robosmc_dof(controller)) + " joints");
    copy_in(q, controller->measured.q);
    copy_in(qdot, controller->measured.qdot);
    copy_in(q_d, controller->reference.q);
    copy_in(qd_dot, controller->reference.qdot);
    copy_in(qd_ddot, controller->reference.qddot);
    copy_in(qd_dddot, controller->reference.qdddot);
    controller->status = controller->controller->update(
        {t, controller->measured, controller->reference}, controller->tau);
    Eigen::Map<robosmc::Vector>(tau, controller->tau.size()) = controller->tau;
    return ROBOSMC_OK;
  } catch (...) {  // only an error path's message can throw
    return internal_error(controller, "robosmc_update");
  }
}

int robosmc_status(const robosmc_controller* controller) {
  return controller ? static_cast<int>(controller->status) : ROBOSMC_STATUS_NOT_CONFIGURED;
}

int robosmc_status_count(const robosmc_controller* controller, int status, long* count,
                         double* first_t) {
  if (!controller) return null_argument(nullptr, "robosmc_status_count", "controller");
  if (status < 0 || status >= robosmc::kStatusCount)
    return fail(controller, ROBOSMC_ERROR_BAD_ARGUMENT,
                "robosmc_status_count: status = " + std::to_string(status) + " must be in [0, " +
                    std::to_string(robosmc::kStatusCount) + ")");
  const robosmc::StatusCount& c =
      controller->controller->status_counts()[static_cast<std::size_t>(status)];
  if (count) *count = c.count;
  if (first_t) *first_t = c.first_t;
  return ROBOSMC_OK;
}

int robosmc_request_switch(robosmc_controller* controller) {
  if (!controller) return null_argument(nullptr, "robosmc_request_switch", "controller");
  auto* sw = dynamic_cast<robosmc::SwitchingController*>(controller->controller);
  if (!sw)
    return fail(controller, ROBOSMC_ERROR_BAD_ARGUMENT,
                "robosmc_request_switch: '" + controller->name + "' is a " +
                    std::string(controller->controller->type()) + ", not a switch");
  sw->request_switch();
  return ROBOSMC_OK;
}

const char* robosmc_status_string(int status) {
  if (status < 0 || status >= robosmc::kStatusCount) return "unknown";
  // the names are string literals: their views end in a NUL
  return robosmc::to_string(static_cast<robosmc::Status>(status)).data();
}

const char* robosmc_result_string(int result) {
  switch (result) {
    case ROBOSMC_OK:
      return "ok";
    case ROBOSMC_ERROR_NULL_ARGUMENT:
      return "null_argument";
    case ROBOSMC_ERROR_BAD_SCENARIO:
      return "bad_scenario";
    case ROBOSMC_ERROR_UNKNOWN_CONTROLLER:
      return "unknown_controller";
    case ROBOSMC_ERROR_SIZE_MISMATCH:
      return "size_mismatch";
    case ROBOSMC_ERROR_BAD_ARGUMENT:
      return "bad_argument";
    case ROBOSMC_ERROR_INTERNAL:
      return "internal";
    default:
      return "unknown";
  }
}

size_t robosmc_signal_count(const robosmc_controller* controller) {
  return controller ? controller->controller->signal_names().size() : 0;
}

const char* robosmc_signal_name(const robosmc_controller* controller, size_t i) {
  if (!controller || i >= robosmc_signal_count(controller)) return nullptr;
  return controller->controller->signal_names()[i].c_str();
}

int robosmc_signals(const robosmc_controller* controller, double* values, size_t n) {
  try {
    if (!controller) return null_argument(nullptr, "robosmc_signals", "controller");
    if (n != robosmc_signal_count(controller))
      return fail(controller, ROBOSMC_ERROR_SIZE_MISMATCH,
                  "robosmc_signals: n = " + std::to_string(n) + ", the controller has " +
                      std::to_string(robosmc_signal_count(controller)) + " signals");
    if (n == 0) return ROBOSMC_OK;
    if (!values) return null_argument(controller, "robosmc_signals", "values");
    controller->controller->signals(controller->signals);
    Eigen::Map<robosmc::Vector>(values, controller->signals.size()) = controller->signals;
    return ROBOSMC_OK;
  } catch (...) {  // only an error path's message can throw
    return internal_error(controller, "robosmc_signals");
  }
}

const char* robosmc_last_error(const robosmc_controller* controller) {
  return controller ? controller->last_error.c_str() : thread_error.c_str();
}

}  // extern "C"
