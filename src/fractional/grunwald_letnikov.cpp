#include "robosmc/fractional/grunwald_letnikov.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "kernels.hpp"

namespace robosmc {

void gl_weights(double order, std::span<double> out) noexcept {
  // Wang 2020, eq. (34): w_j = w_{j-1} (1 - (q+1)/j)
  double w = 1.0;
  for (std::size_t j = 0; j < out.size(); ++j) {
    if (j > 0) w *= 1.0 - (order + 1.0) / static_cast<double>(j);
    out[j] = w;
  }
}

std::vector<double> gl_weights(double order, std::size_t n) {
  std::vector<double> w(n);
  gl_weights(order, w);
  return w;
}

MaybeError GlParams::validate() const {
  if (!std::isfinite(order) || std::abs(order) > 10.0)
    return Error{"order = " + format_number(order) + " must be finite and in [-10, 10]"};
  if (auto e = require_positive("sample_time", sample_time)) return e;
  if (caputo && !(order > 0.0))
    return Error{"caputo with order = " + format_number(order) +
                 ": the Caputo form needs order > 0 (a fractional integral has none)"};
  if (memory.kind == GlMemory::Kind::terms) {
    if (memory.terms < 1 || memory.terms > kMaxGlSamples)
      return Error{"memory.terms = " + std::to_string(memory.terms) + " must be in [1, " +
                   std::to_string(kMaxGlSamples) + "]"};
  } else {
    if (!(memory.max_duration > 0.0) || !std::isfinite(memory.max_duration))
      return Error{"memory.max_duration = " + format_number(memory.max_duration) +
                   " must be > 0 and finite (the full memory is sized for it)"};
    const double samples = std::round(memory.max_duration / sample_time) + 1.0;
    if (samples > static_cast<double>(kMaxGlSamples))
      return Error{"memory.max_duration = " + format_number(memory.max_duration) + " s at sample_time " +
                   format_number(sample_time) + " s needs " + format_number(samples) + " samples, more than " +
                   std::to_string(kMaxGlSamples) + "; shorten it or use SoeOperator"};
  }
  return std::nullopt;
}

MaybeError GrunwaldLetnikov::configure(const GlParams& params) {
  configured_ = false;
  status_ = Status::not_configured;
  if (auto e = params.validate()) return e;
  params_ = params;
  capacity_ = params.memory.kind == GlMemory::Kind::terms
                  ? params.memory.terms
                  : static_cast<std::size_t>(std::round(params.memory.max_duration /
                                                        params.sample_time)) + 1;
  // the weights and h^q in double (configure), rounded to Real once
  const std::vector<double> w = gl_weights(params.order, capacity_);
  weights_.resize(capacity_);
  std::transform(w.begin(), w.end(), weights_.begin(), real);
  buffer_.assign(2 * capacity_, Real(0));
  divide_ = params.order > 0.0;
  scale_ = real(std::pow(params.sample_time, divide_ ? params.order : -params.order));
  configured_ = true;
  reset(0.0);
  return std::nullopt;
}

void GrunwaldLetnikov::reset(Real initial_value) noexcept {
  if (!configured_) return;
  std::fill(buffer_.begin(), buffer_.end(), Real(0));
  pos_ = 0;
  initial_ = std::isfinite(initial_value) ? initial_value : Real(0);
  last_input_ = initial_;
  value_ = 0;
  status_ = Status::ok;
  steps_ = beyond_ = non_finite_ = 0;
}

Real GrunwaldLetnikov::update(Real sample) noexcept {
  if (!configured_) {
    status_ = Status::not_configured;
    return value_ = 0;
  }
  Status status = Status::ok;
  // gate the input: a non-finite sample is replaced by the last finite one
  if (!std::isfinite(sample)) {
    sample = last_input_;
    status = Status::input_not_finite;
    ++non_finite_;
  }
  last_input_ = sample;
  const Real x = params_.caputo ? sample - initial_ : sample;

  // push into the ring (newest first) and its mirror
  pos_ = pos_ == 0 ? capacity_ - 1 : pos_ - 1;
  buffer_[pos_] = x;
  buffer_[pos_ + capacity_] = x;
  ++steps_;
  // a full memory that has filled up drops its oldest sample: a capacity-long window from now on
  if (steps_ > capacity_ && params_.memory.kind == GlMemory::Kind::full) {
    ++beyond_;
    if (status == Status::ok) status = Status::beyond_memory;
  }

  // eq. (32)/(35): h^{-q} Σ_{j < min(k+1, N)} w_j f_{k-j}
  const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(steps_, capacity_));
  const Real sum = detail::dot(weights_.data(), buffer_.data() + pos_, n);
  const Real y = detail::scale_by_step(sum, scale_, divide_);
  if (!std::isfinite(y)) {
    status_ = Status::output_not_finite;
    return value_;
  }
  status_ = status;
  return value_ = y;
}

Real GrunwaldLetnikov::peek(Real sample) const noexcept {
  if (!configured_) return 0;
  if (!std::isfinite(sample)) sample = last_input_;
  const Real x = params_.caputo ? sample - initial_ : sample;
  // the sum as update() would form it: x at j = 0, then the history (newest first from pos_)
  const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(steps_ + 1, capacity_));
  const Real sum = x + (n > 1 ? detail::dot(weights_.data() + 1, buffer_.data() + pos_, n - 1)
                              : Real(0));
  const Real y = detail::scale_by_step(sum, scale_, divide_);
  return std::isfinite(y) ? y : value_;
}

}  // namespace robosmc
