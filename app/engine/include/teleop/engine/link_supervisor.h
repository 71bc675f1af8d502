#pragma once
/// \file Master-side supervision of the master <-> remote link: how old the newest remote
/// sample is, and what that means for the operator. Stale samples => zero rendered force; more
/// than stop_misses => controlled stop (engaged forced off until the operator releases the
/// clutch and the link is back, so re-engaging re-aligns both sides); a long outage =>
/// disconnected. Each event is logged once per outage. noexcept, no allocation.
#include <cstdint>

#include "teleop/core/clock.h"
#include "teleop/core/param.h"
#include "teleop/engine/event_log.h"

namespace teleop {

/// Link-supervision thresholds shared by both sides (scenario `transport.supervision.*`).
struct SupervisionParams {
  int stale_periods = 3;       ///< older than this many periods: zero force / hold the reference
  int stop_misses = 20;        ///< more consecutive misses: controlled stop
  int disconnect_ticks = 200;  ///< no fresh sample for longer: disconnected
  /// Reads `transport.supervision.*` from the resolved transport section at `rate_hz`.
  static SupervisionParams from(const ParamValues& transport, int rate_hz);
};

/// The master's link watchdog.
class LinkSupervisor {
 public:
  LinkSupervisor() = default;
  /// Thresholds `p` at the clock `clock` (event values are in seconds).
  LinkSupervisor(const SupervisionParams& p, const TickClock& clock) noexcept
      : p_(p), clock_(clock) {}

  /// One master tick. `fresh`: a plausible remote packet arrived; `bad`: an implausible one was
  /// dropped; `clutch`: the operator's clutch (the device sample's engaged) this tick. Logs the
  /// events to `log` and ORs their bits into `events`.
  void update(bool fresh, bool bad, bool clutch, EventLog& log, std::uint32_t& events) noexcept;

  /// True after a controlled stop until the clutch is released with the link back: the
  /// master's engaged input is forced off.
  bool blocked() const noexcept { return block_; }
  /// True when the newest sample is recent enough to render force from.
  bool feedback_ok() const noexcept { return up_ && age_ <= p_.stale_periods; }
  /// Ticks since the last fresh remote packet (0 when it arrived this tick).
  std::int64_t age() const noexcept { return age_; }
  /// Remote packets dropped as implausible.
  std::int64_t bad_packets() const noexcept { return bad_; }
  /// True once a remote packet arrived.
  bool up() const noexcept { return up_; }
  /// The thresholds.
  const SupervisionParams& params() const noexcept { return p_; }

 private:
  SupervisionParams p_;
  TickClock clock_;
  std::int64_t age_ = 0;
  std::int64_t bad_ = 0;
  std::uint32_t flags_ = 0;  ///< latched LinkEvent bits of the current outage
  bool block_ = false;
  bool up_ = false;
};

}  // namespace teleop
