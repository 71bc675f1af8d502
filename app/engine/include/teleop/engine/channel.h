#pragma once
/// \file Channel emulation for one direction of the master <-> remote link: constant delay,
/// uniformly jittered delay, i.i.d. loss and Gilbert–Elliott burst loss, all in integer ticks and
/// driven by a seeded std::mt19937_64, so a run with the same seed loses and delays the same
/// packets. Capacity is allocated at construction; push() and pop() never allocate.
#include <cstdint>
#include <random>
#include <vector>

namespace teleop {

/// Parameters of one direction (validated by the scenario table `transport`).
struct ChannelParams {
  int delay_ticks = 0;       ///< constant one-way delay
  int jitter_ticks = 0;      ///< extra delay drawn uniformly from [0, jitter_ticks]
  double loss = 0.0;         ///< i.i.d. loss probability (in the good state of the burst model)
  double burst_enter = 0.0;  ///< Gilbert–Elliott: P(good -> bad) per packet; 0 disables bursts
  double burst_exit = 0.5;   ///< P(bad -> good) per packet
  double burst_loss = 1.0;   ///< loss probability in the bad state
  /// True when the channel passes every packet unchanged in the same tick.
  bool ideal() const noexcept {
    return delay_ticks == 0 && jitter_ticks == 0 && loss <= 0.0 && burst_enter <= 0.0;
  }
};

/// Counters of one direction.
struct ChannelStats {
  std::int64_t sent = 0;       ///< packets offered
  std::int64_t lost = 0;       ///< dropped by the loss models
  std::int64_t delivered = 0;  ///< handed to the receiver as the newest sample
  std::int64_t stale = 0;      ///< arrived after a newer one (reordered by jitter) and discarded
  std::int64_t overflow = 0;   ///< no free slot (cannot happen at one packet per tick)
};

/// A delay line of `T` (plain data) with loss. One instance per direction.
template <typename T>
class Channel {
 public:
  /// `seed` selects the random stream (derive it from the scenario seed and the direction).
  Channel(const ChannelParams& p, std::uint64_t seed)
      : p_(p), rng_(seed), slots_(static_cast<size_t>(p.delay_ticks + p.jitter_ticks + 2)) {}

  /// Offers `value` (sequence number `seq`, increasing) at tick `now`.
  void push(std::int64_t now, std::uint64_t seq, const T& value) noexcept {
    ++stats_.sent;
    if (lost()) {
      ++stats_.lost;
      return;
    }
    std::int64_t due = now + p_.delay_ticks;
    if (p_.jitter_ticks > 0) due += static_cast<std::int64_t>(rng_() % (p_.jitter_ticks + 1ull));
    for (Slot& s : slots_) {
      if (s.used) continue;
      s = {true, due, seq, value};
      return;
    }
    ++stats_.overflow;
  }

  /// Takes the newest packet due by tick `now` into `out`; older due packets are discarded as
  /// stale. Returns false when nothing newer than the last delivered packet arrived.
  bool pop(std::int64_t now, T& out) noexcept {
    Slot* best = nullptr;
    for (Slot& s : slots_) {
      if (!s.used || s.due > now) continue;
      if (s.seq <= last_seq_ && delivered_any_) {
        s.used = false;
        ++stats_.stale;
        continue;
      }
      if (best && best->seq > s.seq) {
        s.used = false;
        ++stats_.stale;
        continue;
      }
      if (best) {
        best->used = false;
        ++stats_.stale;
      }
      best = &s;
    }
    if (!best) return false;
    out = best->value;
    last_seq_ = best->seq;
    delivered_any_ = true;
    best->used = false;
    ++stats_.delivered;
    return true;
  }

  const ChannelStats& stats() const noexcept { return stats_; }
  const ChannelParams& params() const noexcept { return p_; }

 private:
  struct Slot {
    bool used = false;
    std::int64_t due = 0;
    std::uint64_t seq = 0;
    T value{};
  };

  // Uniform double in [0, 1) from the top 53 bits (portable, unlike
  // std::uniform_real_distribution).
  double uniform() noexcept { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

  bool lost() noexcept {
    if (p_.burst_enter > 0.0) {
      const double u = uniform();
      bad_ = bad_ ? !(u < p_.burst_exit) : (u < p_.burst_enter);
      if (bad_) return uniform() < p_.burst_loss;
    }
    return p_.loss > 0.0 && uniform() < p_.loss;
  }

  ChannelParams p_;
  std::mt19937_64 rng_;
  std::vector<Slot> slots_;
  ChannelStats stats_;
  std::uint64_t last_seq_ = 0;
  bool delivered_any_ = false;
  bool bad_ = false;
};

}  // namespace teleop
