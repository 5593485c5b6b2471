#include "robosmc/sim/perturbation.hpp"

#include <cmath>

namespace robosmc {

std::string_view to_string(PerturbationKind kind) noexcept {
  switch (kind) {
    case PerturbationKind::constant: return "constant";
    case PerturbationKind::sinusoid: return "sinusoid";
    case PerturbationKind::uniform: return "uniform";
    case PerturbationKind::gaussian: return "gaussian";
    case PerturbationKind::spring_damper: return "spring_damper";
  }
  return "unknown";
}

MaybeError PerturbationParams::validate(Eigen::Index dof) const {
  if (!(end_time > start_time))
    return Error{"end_time must be > start_time"};
  if (auto err = require_nonnegative("bandwidth", bandwidth)) return err;
  switch (kind) {
    case PerturbationKind::constant:
      return first_error(require_size("amplitude", amplitude, dof),
                         require_finite("amplitude", amplitude));
    case PerturbationKind::sinusoid:
      return first_error(require_size("amplitude", amplitude, dof),
                         require_finite("amplitude", amplitude),
                         require_size("frequency", frequency, dof),
                         require_finite("frequency", frequency),
                         phase.size() ? require_size("phase", phase, dof) : std::nullopt,
                         require_finite("phase", phase));
    case PerturbationKind::uniform:
    case PerturbationKind::gaussian:
      return first_error(require_size("amplitude", amplitude, dof),
                         require_nonnegative("amplitude", amplitude));
    case PerturbationKind::spring_damper:
      return first_error(require_size("stiffness", stiffness, dof),
                         require_finite("stiffness", stiffness),
                         require_size("damping", damping, dof), require_finite("damping", damping));
  }
  return std::nullopt;
}

MaybeError Perturbation::configure(const PerturbationParams& params, Eigen::Index dof) {
  if (auto err = params.validate(dof)) return err;
  p_ = params;
  if (p_.kind == PerturbationKind::sinusoid && p_.phase.size() == 0) p_.phase = Vector::Zero(dof);
  q0_ = Vector::Zero(dof);
  held_ = Vector::Zero(dof);
  filtered_ = Vector::Zero(dof);
  return std::nullopt;
}

void Perturbation::reset(const JointState& x0) noexcept {
  q0_ = x0.q;
  held_.setZero();
  filtered_.setZero();
  t_sample_ = 0.0;
}

void Perturbation::on_sample(double t, std::mt19937_64& rng) noexcept {
  if (!random()) return;
  // advance the filter to this sample instant with the previous held input
  if (p_.bandwidth > 0.0) {
    const double decay = std::exp(-p_.bandwidth * (t - t_sample_));
    filtered_ = held_ + (filtered_ - held_) * decay;
  }
  t_sample_ = t;
  for (Eigen::Index i = 0; i < held_.size(); ++i) {
    const double a = p_.amplitude[i];
    if (p_.kind == PerturbationKind::uniform) {
      held_[i] = a * (2.0 * std::generate_canonical<double, 53>(rng) - 1.0);
    } else {
      // Box–Muller on two uniforms: portable, unlike std::normal_distribution's algorithm
      const double u1 = 1.0 - std::generate_canonical<double, 53>(rng);
      const double u2 = std::generate_canonical<double, 53>(rng);
      held_[i] = a * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
    }
  }
}

void Perturbation::add_to(double t, const JointState& x, Eigen::Ref<Vector> out) const noexcept {
  if (t < p_.start_time || t >= p_.end_time) return;
  switch (p_.kind) {
    case PerturbationKind::constant: out += p_.amplitude; break;
    case PerturbationKind::sinusoid:
      for (Eigen::Index i = 0; i < out.size(); ++i)
        out[i] += p_.amplitude[i] * std::sin(p_.frequency[i] * t + p_.phase[i]);
      break;
    case PerturbationKind::uniform:
    case PerturbationKind::gaussian:
      if (p_.bandwidth > 0.0) {
        const double decay = std::exp(-p_.bandwidth * (t - t_sample_));
        out += held_ + (filtered_ - held_) * decay;
      } else {
        out += held_;
      }
      break;
    case PerturbationKind::spring_damper:
      out -= p_.stiffness.cwiseProduct(x.q - q0_) + p_.damping.cwiseProduct(x.qdot);
      break;
  }
}

}  // namespace robosmc
