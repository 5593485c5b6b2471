#pragma once
/// \file
/// The binding files' entry points (python/src/*.cpp) and the one C++ type they share: the
/// trampoline through which a controller written in Python plugs into the C++ simulator.

#include <memory>
#include <string>
#include <vector>

#include "python/src/convert.hpp"
#include "robosmc/control/controller.hpp"

namespace robosmc::python {

void bind_controllers(py::module_& m);
void bind_estimators(py::module_& m);  // models, differentiators, the SPO, fractional operators,
                                       // trajectories
void bind_simulation(py::module_& m);  // scenarios, runs, metrics, campaigns

/// robosmc.Controller: the C++ Controller with its control law in Python. Python's compute(t, q,
/// qdot, ref) returns tau (or (tau, status)); optional do_reset(q0, qdot0, t0) and signals().
/// Not real-time: every update takes the GIL and calls into the interpreter. An exception raised
/// by the Python code cannot cross the noexcept update(): it is kept, the command is held from
/// then on (as for a non-finite output), and the binding re-raises it when the call from Python
/// (update, run) returns.
class PyController : public Controller {
 public:
  std::string_view type() const noexcept override { return type_name_; }
  /// What the Python subclass's __init__ calls (Controller.__init__(dof, signal_names, type)).
  void setup(Eigen::Index dof, std::vector<std::string> signal_names, std::string type_name);
  /// Re-raises the kept Python exception, if any (with the GIL held).
  void raise_pending();
  bool has_pending() const noexcept { return pending_ != nullptr; }

  void signals(Eigen::Ref<Vector> out) const noexcept override;

 protected:
  void do_reset(const JointState& x0, double t0) noexcept override;
  Status compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept override;

 private:
  void keep(std::unique_ptr<py::error_already_set> error) const noexcept;
  std::string type_name_ = "python";
  mutable std::unique_ptr<py::error_already_set> pending_;
};

/// After a call that ran `controller` from C++: re-raises what its Python code raised.
void raise_pending(Controller& controller);

}  // namespace robosmc::python
