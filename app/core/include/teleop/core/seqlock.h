#pragma once
/// \file A single-writer seqlock for small trivially copyable values: the writer never waits,
/// readers never block it and retry (boundedly) while a write is in progress. No allocation, no
/// lock; the payload is stored as relaxed atomic words, so there is no data race in the C++
/// memory model.
#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace teleop {

/// Latest-value slot shared between one writer thread and any number of reader threads.
template <typename T>
class Seqlock {
  static_assert(std::is_trivially_copyable_v<T>, "Seqlock holds trivially copyable values");
  static constexpr std::size_t kWords = (sizeof(T) + 7) / 8;

 public:
  /// Starts holding `initial`.
  explicit Seqlock(const T& initial = T{}) noexcept { store(initial); }

  /// Writer side (one thread at a time): publishes `v`. Wait-free.
  void store(const T& v) noexcept {
    std::array<std::uint64_t, kWords> buf{};
    std::memcpy(buf.data(), &v, sizeof(T));
    const std::uint32_t s = seq_.load(std::memory_order_relaxed);
    seq_.store(s + 1, std::memory_order_relaxed);  // odd: write in progress
    std::atomic_thread_fence(std::memory_order_release);
    for (std::size_t i = 0; i < kWords; ++i) words_[i].store(buf[i], std::memory_order_relaxed);
    seq_.store(s + 2, std::memory_order_release);
  }

  /// Reader side: copies a consistent value into `out` and returns true; false (and `out`
  /// untouched) when `max_tries` attempts all overlapped a write, so a reader never spins
  /// unboundedly on a real-time path.
  bool load(T& out, int max_tries = 64) const noexcept {
    for (int attempt = 0; attempt < max_tries; ++attempt) {
      const std::uint32_t s1 = seq_.load(std::memory_order_acquire);
      if (s1 & 1u) continue;
      std::array<std::uint64_t, kWords> buf;
      for (std::size_t i = 0; i < kWords; ++i) buf[i] = words_[i].load(std::memory_order_relaxed);
      std::atomic_thread_fence(std::memory_order_acquire);
      if (seq_.load(std::memory_order_relaxed) != s1) continue;
      std::memcpy(static_cast<void*>(&out), buf.data(), sizeof(T));
      return true;
    }
    return false;
  }

  /// Number of completed writes (for readers that want to know whether anything changed).
  std::uint32_t version() const noexcept { return seq_.load(std::memory_order_acquire) / 2; }

 private:
  std::atomic<std::uint32_t> seq_{0};
  std::array<std::atomic<std::uint64_t>, kWords> words_{};
};

}  // namespace teleop
