#include "robosmc/fractional/composite.hpp"

#include <algorithm>

namespace robosmc {

GlParams composite_gl_params(double alpha, double sample_time, GlMemory memory) {
  GlParams p;
  p.order = 2.0 - alpha;  // D¹ D^{−α} D¹ = D^{2−α} (exact for the discrete weights)
  p.sample_time = sample_time;
  p.memory = memory;
  return p;
}

SoeParams composite_soe_params(double alpha, double sample_time, double tolerance,
                               std::size_t max_history) {
  SoeParams p;
  p.order = 2.0 - alpha;
  p.sample_time = sample_time;
  p.tolerance = tolerance;
  p.max_history = max_history;
  return p;
}

MaybeError GlChain::configure(double alpha, double sample_time, GlMemory memory) {
  status_ = Status::not_configured;
  GlParams p;
  p.sample_time = sample_time;
  p.memory = memory;
  p.order = 1.0;
  if (auto e = first_.configure(p)) return with_context(e, "GlChain D^1: ");
  p.order = -alpha;
  if (auto e = middle_.configure(p)) return with_context(e, "GlChain D^-alpha: ");
  p.order = 1.0;
  if (auto e = last_.configure(p)) return with_context(e, "GlChain D^1: ");
  reset(0);
  return std::nullopt;
}

void GlChain::reset(Real initial_value) noexcept {
  first_.reset(initial_value);
  middle_.reset(0);
  last_.reset(0);
  value_ = 0;
  status_ = first_.configured() && last_.configured() ? Status::ok : Status::not_configured;
}

Real GlChain::update(Real sample) noexcept {
  value_ = last_.update(middle_.update(first_.update(sample)));
  status_ = worst(worst(first_.status(), middle_.status()), last_.status());
  return value_;
}

}  // namespace robosmc
