#pragma once
/// \file
/// Several fast full-memory GL operators (the SoeOperator of soe_operator.hpp) advanced together:
/// one channel per joint of a controller, each with its own order, tolerance and history, all
/// stepped by one update() call.
///
/// **Why a bank.** A 7-DOF law applies the same operator to every joint at every sample. Kept in
/// one structure of arrays (every channel's e^{−s_i}, c_i e^{−s_i K0} and history sums in three
/// contiguous buffers), the channels' independent sums overlap in the CPU instead of running one
/// call after another, and the sum over the exponentials runs as four-wide SIMD: AVX2 where the
/// CPU has it (chosen at run time), SSE2 pairs otherwise, from the same portable vector code
/// (GCC vector extensions). Both kernels add the same products in the same order as the scalar
/// loop SoeOperator always had (four partial sums, lane k summing i ≡ k mod 4), so every kernel
/// gives the same bits, and a bank channel the same bits as a SoeOperator with its parameters
/// (tested).
///
/// Usage:
/// \code
///   robosmc::SoeBank d;
///   std::vector<robosmc::SoeParams> joints(7);  // order, sample_time, tolerance per joint
///   if (auto err = d.configure(joints)) { /* err->message names the channel */ }
///   d.reset(e0);       // one initial value per channel
///   d.update(e, y);    // every sample: 7 inputs in, 7 outputs out
/// \endcode

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "robosmc/core/error.hpp"
#include "robosmc/core/status.hpp"
#include "robosmc/fractional/exponential_sum.hpp"

namespace robosmc {

/// The SIMD kernel of a SoeBank's exponential sums (both give the same bits).
enum class SoeKernel : std::uint8_t {
  portable,  ///< GCC vector extensions as the build's baseline ISA (SSE2 pairs on x86-64)
  avx2,      ///< the same code compiled for AVX2 (four doubles per instruction), no FMA
};

/// The fastest kernel this CPU runs (avx2 if it reports AVX2, else portable).
SoeKernel best_soe_kernel() noexcept;
/// "portable" | "avx2".
const char* to_string(SoeKernel kernel) noexcept;

/// Channels of fast full-memory GL operators (see the file comment and SoeOperator for the maths,
/// the error bound and the per-channel contract).
///
/// Real-time contract: configure() allocates and fits the exponentials; reset(), update() and
/// peek() never allocate, are noexcept and never return a non-finite value. update() with spans
/// of the wrong size reads nothing, writes nothing and sets every channel's status to
/// size_mismatch.
class SoeBank {
 public:
  /// Validates and fits every channel (an error names the channel: "channel 3: order = ...", or
  /// "joint 3: ..." with channel_name "joint"), sizes the buffers. `kernel`: the SIMD kernel
  /// (default best_soe_kernel(); avx2 on a CPU without it is an error). Not real-time safe.
  MaybeError configure(std::span<const SoeParams> channels,
                       std::optional<SoeKernel> kernel = std::nullopt,
                       std::string_view channel_name = "channel");

  /// Clears every history; `initial[c]` is channel c's f(t0) (subtracted when caputo). A size
  /// other than channels() sets every status to size_mismatch and clears nothing.
  void reset(std::span<const double> initial) noexcept;
  /// Clears every history with f(t0) = `initial` on every channel.
  void reset(double initial = 0.0) noexcept;

  /// Pushes f_k of every channel (samples[c]) and writes y_k (out[c]).
  void update(std::span<const double> samples, std::span<double> out) noexcept;

  /// The value update() would give channel c for `sample`, without changing any state.
  double peek(std::size_t c, double sample) const noexcept;

  std::size_t channels() const noexcept { return channels_.size(); }
  bool configured() const noexcept { return configured_; }
  SoeKernel kernel() const noexcept { return kernel_; }
  std::uint64_t steps() const noexcept { return steps_; }

  // channel c (c < channels())
  double value(std::size_t c) const noexcept { return channels_[c].value; }
  Status status(std::size_t c) const noexcept { return channels_[c].status; }
  const SoeParams& params(std::size_t c) const noexcept { return channels_[c].params; }
  /// n, the number of exponentials (0 for integer orders or L <= K0).
  std::size_t num_exponentials(std::size_t c) const noexcept {
    return channels_[c].sum.exponents.size();
  }
  const ExponentialSum& exponential_sum(std::size_t c) const noexcept { return channels_[c].sum; }
  /// m = ⌈q⌉: backward differences (m > 0) or running sums (m < 0) applied before the sum.
  int integer_steps(std::size_t c) const noexcept { return channels_[c].m; }
  /// The bound ε_w h^{−p} max|g| Σ_{j=K0}^{k} w_j^{(p)} on |value(c) − full-memory GL| for the
  /// last step (rounding not included); +∞ past max_history.
  double error_bound(std::size_t c) const noexcept;
  std::uint64_t steps_beyond_memory(std::size_t c) const noexcept { return channels_[c].beyond; }
  std::uint64_t non_finite_inputs(std::size_t c) const noexcept { return channels_[c].non_finite; }

 private:
  friend struct SoeBankKernels;  // the update loop, compiled once per SoeKernel (soe_bank.cpp)

  // one channel's constants, offsets into the shared buffers and state
  struct Channel {
    SoeParams params{};
    ExponentialSum sum;
    int m = 0;                            // ⌈q⌉
    double p = 0.0;                       // q − m
    std::size_t k0 = 1;                   // exact window length
    double h = 0.0;                       // sample time
    double scale = 1.0;                   // h^{−p}
    std::size_t tail = 0, tail_size = 0;  // a_, b_, hist_[tail, tail + tail_size), padded to 4
    std::size_t window = 0;               // window_w_[window, window + k0): w_j^{(p)}, j < K0
    std::size_t ring = 0, pos = 0;        // ring_[ring, ring + 2 k0): g newest first from pos
    std::size_t level = 0;                // level_, level_c_[level, level + |m|)
    double initial = 0.0;
    double last_input = 0.0;
    double value = 0.0;
    // error bound bookkeeping: w_k^{(p)} by recursion, Σ_{j=K0}^{k} w_j^{(p)}, max |g|
    double w_next = 0.0;
    double tail_weight_sum = 0.0;
    double g_max = 0.0;
    Status status = Status::not_configured;
    std::uint64_t beyond = 0;
    std::uint64_t non_finite = 0;
  };

  void reset_channel(Channel& ch, double initial) noexcept;
  // g_k from the sample (integer steps); writes the new level state into level/level_c
  double integer_part(const Channel& ch, double sample, double* level,
                      double* level_c) const noexcept;

  std::vector<Channel> channels_;
  std::vector<double> a_, b_, hist_;  // e^{−s_i}, c_i e^{−s_i K0}, history sums (all channels)
  std::vector<double> window_w_, ring_, level_, level_c_;
  std::uint64_t steps_ = 0;
  SoeKernel kernel_ = SoeKernel::portable;
  bool configured_ = false;
};

}  // namespace robosmc
