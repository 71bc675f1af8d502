#pragma once
/// \file A wait-free single-producer / single-consumer ring of trivially copyable values. The
/// control loop pushes (never blocks, never allocates); the GUI or the log writer pops.
#include <array>
#include <atomic>
#include <cstddef>
#include <type_traits>

namespace teleop {

/// Fixed-capacity SPSC ring; `Capacity` must be a power of two. One slot stays empty.
template <typename T, std::size_t Capacity>
class SpscRing {
  static_assert(std::is_trivially_copyable_v<T>, "SpscRing holds trivially copyable values");
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0, "Capacity: power of two");

 public:
  /// Producer side: copies `v` in; false (and nothing written) when the ring is full.
  bool push(const T& v) noexcept {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    const std::size_t next = (head + 1) & (Capacity - 1);
    if (next == tail_.load(std::memory_order_acquire)) return false;
    slots_[head] = v;
    head_.store(next, std::memory_order_release);
    return true;
  }

  /// Consumer side: moves the oldest value into `out`; false when empty.
  bool pop(T& out) noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return false;
    out = slots_[tail];
    tail_.store((tail + 1) & (Capacity - 1), std::memory_order_release);
    return true;
  }

  /// Approximate number of queued values (exact when called by either side while idle).
  std::size_t size() const noexcept {
    const std::size_t h = head_.load(std::memory_order_acquire);
    const std::size_t t = tail_.load(std::memory_order_acquire);
    return (h - t) & (Capacity - 1);
  }

  /// Maximum number of values the ring holds at once.
  static constexpr std::size_t capacity() noexcept { return Capacity - 1; }

 private:
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
  alignas(64) std::array<T, Capacity> slots_{};
};

}  // namespace teleop
