#include "robosmc/fractional/soe_bank.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "kernels.hpp"
#include "robosmc/fractional/grunwald_letnikov.hpp"

namespace robosmc {
namespace {

constexpr std::size_t kLanes = 4;       // the tail sums are padded to a multiple of this
constexpr double kWeightShare = 0.25;   // weights are fitted to this share of the tolerance
constexpr std::size_t kMaxLevels = 10;  // |m| <= 10 (SoeParams: |order| <= 10)

#if defined(__x86_64__) || defined(__i386__)
constexpr bool kHasAvx2Kernel = true;
#else
constexpr bool kHasAvx2Kernel = false;
#endif

// one SIMD register of doubles: Pair for the portable kernel (SSE2 on x86-64, NEON on arm64), Quad
// for AVX2 (a Quad without AVX2 is split by GCC element by element: five times slower)
using Pair = double __attribute__((vector_size(2 * sizeof(double))));
using Quad = double __attribute__((vector_size(4 * sizeof(double))));

// Σ_i c_i e^{−s_i K0} H_i after H_i ← e^{−s_i} H_i + g_{k−K0}, over n (a multiple of 4) terms:
// partial sum l adds the terms i ≡ l (mod 4) in order, then (t0 + t1) + (t2 + t3) — the scalar
// loop's four partial sums exactly, for either width W. The new H go to updated (nullptr: not
// kept).
template <std::size_t W>
[[gnu::always_inline]] inline double tail_sum(const double* a, const double* b, const double* hist,
                                              double* updated, std::size_t n,
                                              double leaving) noexcept {
  if constexpr (W == 4) {
    Quad acc = {0.0, 0.0, 0.0, 0.0};
    const Quad add = {leaving, leaving, leaving, leaving};
    for (std::size_t i = 0; i < n; i += 4) {
      Quad av, bv, hv;
      std::memcpy(&av, a + i, sizeof av);
      std::memcpy(&bv, b + i, sizeof bv);
      std::memcpy(&hv, hist + i, sizeof hv);
      const Quad h = av * hv + add;
      acc += bv * h;
      if (updated != nullptr) std::memcpy(updated + i, &h, sizeof h);
    }
    return (acc[0] + acc[1]) + (acc[2] + acc[3]);
  } else {
    static_assert(W == 2);
    Pair lo = {0.0, 0.0}, hi = {0.0, 0.0};  // partial sums 0, 1 and 2, 3
    const Pair add = {leaving, leaving};
    for (std::size_t i = 0; i < n; i += 4) {
      Pair a0, a1, b0, b1, h0, h1;
      std::memcpy(&a0, a + i, sizeof a0);
      std::memcpy(&a1, a + i + 2, sizeof a1);
      std::memcpy(&b0, b + i, sizeof b0);
      std::memcpy(&b1, b + i + 2, sizeof b1);
      std::memcpy(&h0, hist + i, sizeof h0);
      std::memcpy(&h1, hist + i + 2, sizeof h1);
      const Pair x0 = a0 * h0 + add, x1 = a1 * h1 + add;
      lo += b0 * x0;
      hi += b1 * x1;
      if (updated != nullptr) {
        std::memcpy(updated + i, &x0, sizeof x0);
        std::memcpy(updated + i + 2, &x1, sizeof x1);
      }
    }
    return (lo[0] + lo[1]) + (hi[0] + hi[1]);
  }
}

}  // namespace

// The update loop: one body, compiled for the baseline ISA and for AVX2
struct SoeBankKernels {
  using Channel = SoeBank::Channel;

  // h^{−p} (window + tail) for the new g before it is pushed; the history sums after the step
  // go to `updated` (nullptr: not kept); W: the SIMD width of the tail sum
  template <std::size_t W>
  [[gnu::always_inline]] static double fractional_part(const SoeBank& bank, const Channel& ch,
                                                       double g, double leaving,
                                                       double* updated) noexcept {
    // exact window Σ_{j < K0} w_j^{(p)} g_{k−j}: g at j = 0, then g_{k−1} … from the ring
    double sum = g + (ch.k0 > 1 ? detail::dot(bank.window_w_.data() + ch.window + 1,
                                              bank.ring_.data() + ch.ring + ch.pos, ch.k0 - 1)
                                : 0.0);
    sum += tail_sum<W>(bank.a_.data() + ch.tail, bank.b_.data() + ch.tail,
                       bank.hist_.data() + ch.tail, updated, ch.tail_size, leaving);
    return sum * ch.scale;
  }

  template <std::size_t W>
  [[gnu::always_inline]] static void advance(SoeBank& bank, std::span<const double> samples,
                                             std::span<double> out) noexcept {
    const std::uint64_t k = bank.steps_;
    for (std::size_t c = 0; c < bank.channels_.size(); ++c) {
      Channel& ch = bank.channels_[c];
      double sample = samples[c];
      Status status = Status::ok;
      if (!std::isfinite(sample)) {
        sample = ch.last_input;
        status = Status::input_not_finite;
        ++ch.non_finite;
      }
      ch.last_input = sample;
      const double g = bank.integer_part(ch, sample, bank.level_.data() + ch.level,
                                         bank.level_c_.data() + ch.level);
      // the sample leaving the exact window feeds the history sums; then g joins the window
      double* ring = bank.ring_.data() + ch.ring;
      const double leaving = ring[ch.pos + ch.k0 - 1];
      const double y = fractional_part<W>(bank, ch, g, leaving, bank.hist_.data() + ch.tail);
      ch.pos = ch.pos == 0 ? ch.k0 - 1 : ch.pos - 1;
      ring[ch.pos] = g;
      ring[ch.pos + ch.k0] = g;

      // error-bound bookkeeping (three flops): Σ_{j=K0}^{k} w_j^{(p)} and max |g|
      if (k >= ch.k0 && k <= ch.sum.max_history) {
        ch.tail_weight_sum += ch.w_next;
        ch.w_next *= 1.0 - (ch.p + 1.0) / static_cast<double>(k + 1);
      }
      ch.g_max = std::max(ch.g_max, std::abs(g));
      if (k > ch.sum.max_history && ch.tail_size > 0) {
        ++ch.beyond;
        if (status == Status::ok) status = Status::beyond_memory;
      }
      if (std::isfinite(y)) {
        ch.status = status;
        ch.value = y;
      } else {
        ch.status = Status::output_not_finite;  // the last finite value stays
      }
      out[c] = ch.value;
    }
    ++bank.steps_;
  }

  static void advance_portable(SoeBank& bank, std::span<const double> samples,
                               std::span<double> out) noexcept {
    advance<2>(bank, samples, out);
  }

#if defined(__x86_64__) || defined(__i386__)
  [[gnu::target("avx2")]] static void advance_avx2(SoeBank& bank, std::span<const double> samples,
                                                   std::span<double> out) noexcept {
    advance<4>(bank, samples, out);
  }
#endif
};

SoeKernel best_soe_kernel() noexcept {
#if defined(__x86_64__) || defined(__i386__)
  if (__builtin_cpu_supports("avx2")) return SoeKernel::avx2;
#endif
  return SoeKernel::portable;
}

const char* to_string(SoeKernel kernel) noexcept {
  return kernel == SoeKernel::avx2 ? "avx2" : "portable";
}

MaybeError SoeBank::configure(std::span<const SoeParams> channels, std::optional<SoeKernel> kernel,
                              std::string_view channel_name) {
  configured_ = false;
  for (auto& ch : channels_) ch.status = Status::not_configured;
  const SoeKernel chosen = kernel.value_or(best_soe_kernel());
  if (chosen == SoeKernel::avx2 && (!kHasAvx2Kernel || best_soe_kernel() != SoeKernel::avx2))
    return Error{"kernel = avx2: this CPU (or build target) has no AVX2"};
  if (channels.empty()) return Error{"channels: none given (a bank needs at least one)"};
  std::vector<Channel> built(channels.size());
  std::vector<double> a, b, window_w;
  std::size_t ring_size = 0, level_size = 0;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const SoeParams& params = channels[c];
    const std::string where = std::string(channel_name) + " " + std::to_string(c) + ": ";
    if (auto e = params.validate()) return with_context(e, where);
    Channel& ch = built[c];
    // integer part m = ⌈q⌉, fractional part p = q − m in (−1, 0]
    ch.m = static_cast<int>(std::ceil(params.order));
    ch.p = params.order - ch.m;
    ch.sum.order = ch.p;
    if (ch.p != 0.0) {
      if (auto e = fit_exponential_sum(ch.p, kWeightShare * params.tolerance, params.exact_terms,
                                       params.max_history, ch.sum))
        return with_context(e, where);
    }
    ch.params = params;
    ch.h = params.sample_time;
    ch.scale = std::pow(ch.h, -ch.p);
    ch.k0 = ch.p == 0.0 ? 1 : params.exact_terms;
    ch.window = window_w.size();
    const std::vector<double> w = gl_weights(ch.p, ch.k0);
    window_w.insert(window_w.end(), w.begin(), w.end());
    ch.ring = ring_size;
    ring_size += 2 * ch.k0;
    ch.level = level_size;
    level_size += static_cast<std::size_t>(std::abs(ch.m));
    const std::size_t n = ch.sum.exponents.size();
    ch.tail = a.size();
    ch.tail_size = (n + kLanes - 1) / kLanes * kLanes;
    a.resize(ch.tail + ch.tail_size, 0.0);
    b.resize(ch.tail + ch.tail_size, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      a[ch.tail + i] = std::exp(-ch.sum.exponents[i]);
      b[ch.tail + i] =
          ch.sum.coefficients[i] * std::exp(-ch.sum.exponents[i] * static_cast<double>(ch.k0));
    }
  }
  channels_ = std::move(built);
  a_ = std::move(a);
  b_ = std::move(b);
  hist_.assign(a_.size(), 0.0);
  window_w_ = std::move(window_w);
  ring_.assign(ring_size, 0.0);
  level_.assign(level_size, 0.0);
  level_c_.assign(level_size, 0.0);
  kernel_ = chosen;
  configured_ = true;
  reset(0.0);
  return std::nullopt;
}

void SoeBank::reset_channel(Channel& ch, double initial_value) noexcept {
  std::fill_n(ring_.begin() + static_cast<std::ptrdiff_t>(ch.ring), 2 * ch.k0, 0.0);
  std::fill_n(hist_.begin() + static_cast<std::ptrdiff_t>(ch.tail), ch.tail_size, 0.0);
  const auto levels = static_cast<std::size_t>(std::abs(ch.m));
  std::fill_n(level_.begin() + static_cast<std::ptrdiff_t>(ch.level), levels, 0.0);
  std::fill_n(level_c_.begin() + static_cast<std::ptrdiff_t>(ch.level), levels, 0.0);
  ch.pos = 0;
  ch.initial = std::isfinite(initial_value) ? initial_value : 0.0;
  ch.last_input = ch.initial;
  ch.value = 0.0;
  // w_{K0}^{(p)}: the first tail weight, advanced by the recursion at each step past K0
  ch.w_next = window_w_[ch.window + ch.k0 - 1] * (1.0 - (ch.p + 1.0) / static_cast<double>(ch.k0));
  ch.tail_weight_sum = 0.0;
  ch.g_max = 0.0;
  ch.status = Status::ok;
  ch.beyond = ch.non_finite = 0;
}

void SoeBank::reset(std::span<const double> initial) noexcept {
  if (!configured_) return;
  if (initial.size() != channels_.size()) {
    for (auto& ch : channels_) ch.status = Status::size_mismatch;
    return;
  }
  for (std::size_t c = 0; c < channels_.size(); ++c) reset_channel(channels_[c], initial[c]);
  steps_ = 0;
}

void SoeBank::reset(double initial) noexcept {
  if (!configured_) return;
  for (auto& ch : channels_) reset_channel(ch, initial);
  steps_ = 0;
}

void SoeBank::update(std::span<const double> samples, std::span<double> out) noexcept {
  if (!configured_) {
    std::fill(out.begin(), out.end(), 0.0);
    return;
  }
  if (samples.size() != channels_.size() || out.size() != channels_.size()) {
    for (auto& ch : channels_) ch.status = Status::size_mismatch;
    return;
  }
#if defined(__x86_64__) || defined(__i386__)
  if (kernel_ == SoeKernel::avx2) return SoeBankKernels::advance_avx2(*this, samples, out);
#endif
  SoeBankKernels::advance_portable(*this, samples, out);
}

double SoeBank::integer_part(const Channel& ch, double sample, double* level,
                             double* level_c) const noexcept {
  double g = ch.params.caputo ? sample - ch.initial : sample;
  const double* prev = level_.data() + ch.level;
  const double* prev_c = level_c_.data() + ch.level;
  const auto levels = static_cast<std::size_t>(std::abs(ch.m));
  if (ch.m > 0) {
    // m backward differences / h
    for (std::size_t l = 0; l < levels; ++l) {
      const double d = (g - prev[l]) / ch.h;
      level[l] = g;
      g = d;
    }
  } else if (ch.m < 0) {
    // |m| running sums · h, compensated (Kahan)
    for (std::size_t l = 0; l < levels; ++l) {
      const double y = g * ch.h - prev_c[l];
      const double t = prev[l] + y;
      level_c[l] = (t - prev[l]) - y;
      level[l] = t;
      g = t;
    }
  }
  return g;
}

double SoeBank::peek(std::size_t c, double sample) const noexcept {
  if (!configured_ || c >= channels_.size()) return 0.0;
  const Channel& ch = channels_[c];
  if (!std::isfinite(sample)) sample = ch.last_input;
  double level[kMaxLevels], level_c[kMaxLevels];
  const double g = integer_part(ch, sample, level, level_c);
  const double leaving = ring_[ch.ring + ch.pos + ch.k0 - 1];
  const double y = SoeBankKernels::fractional_part<2>(*this, ch, g, leaving, nullptr);
  return std::isfinite(y) ? y : ch.value;
}

double SoeBank::error_bound(std::size_t c) const noexcept {
  if (!configured_ || c >= channels_.size()) return 0.0;
  const Channel& ch = channels_[c];
  if (steps_ > ch.sum.max_history + 1 && ch.tail_size > 0)
    return std::numeric_limits<double>::infinity();
  return kWeightShare * ch.params.tolerance * ch.scale * ch.g_max * ch.tail_weight_sum;
}

}  // namespace robosmc
