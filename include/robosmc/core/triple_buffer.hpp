#pragma once
/// \file
/// A lock-free single-producer/single-consumer mailbox for the newest value: a triple buffer.
/// The writer fills its own slot and swaps it with the middle one in one atomic exchange; the
/// reader swaps the middle slot with its own when the writer marked it fresh. Each slot belongs to
/// one side at a time (handed over by the exchange, acquire-release), so there is no data race
/// and no torn value, neither side ever waits, and nothing allocates after construction. A value
/// the reader did not pick up before the next publish() is replaced: the reader sees the newest.

#include <array>
#include <atomic>

namespace robosmc {

template <class T>
class TripleBuffer {
 public:
  /// Every slot starts as a copy of `initial` (sizes every buffer a T holds). Not real-time.
  explicit TripleBuffer(const T& initial) : slots_{initial, initial, initial} {}
  TripleBuffer(const TripleBuffer&) = delete;
  TripleBuffer& operator=(const TripleBuffer&) = delete;

  // ---- writer side (one thread) ----
  /// The slot to fill before publish(); the writer's alone until then.
  T& back() noexcept { return slots_[back_]; }
  /// Hands the filled slot to the reader as the newest value.
  void publish() noexcept {
    back_ = middle_.exchange(back_ | kFresh, std::memory_order_acq_rel) & kIndex;
  }

  // ---- reader side (one thread) ----
  /// Takes the newest published value into front(), if there is one the reader has not taken;
  /// returns whether it did.
  bool refresh() noexcept {
    if (!(middle_.load(std::memory_order_relaxed) & kFresh)) return false;
    front_ = middle_.exchange(front_, std::memory_order_acq_rel) & kIndex;
    return true;
  }
  /// The value last taken by refresh() (the initial one before any).
  const T& front() const noexcept { return slots_[front_]; }

 private:
  static constexpr unsigned kIndex = 3u, kFresh = 4u;
  std::array<T, 3> slots_;
  unsigned back_ = 0;                 // the writer's slot
  std::atomic<unsigned> middle_{1u};  // the slot in between, with the fresh mark
  unsigned front_ = 2;                // the reader's slot
};

}  // namespace robosmc
