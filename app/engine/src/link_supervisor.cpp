#include "teleop/engine/link_supervisor.h"

#include <cmath>

#include "teleop/engine/remote_link.h"

namespace teleop {

SupervisionParams SupervisionParams::from(const ParamValues& t, int rate_hz) {
  SupervisionParams s;
  s.stale_periods = static_cast<int>(t.integer("supervision.stale_periods"));
  s.stop_misses = static_cast<int>(t.integer("supervision.stop_misses"));
  s.disconnect_ticks =
      static_cast<int>(std::lround(t.scalar("supervision.disconnect_ms") * rate_hz / 1000.0));
  return s;
}

void LinkSupervisor::update(bool fresh, bool bad, bool clutch, EventLog& log,
                            std::uint32_t& events) noexcept {
  if (bad) {
    ++bad_;
    events |= kEventLinkBadPacket;
    if (!(flags_ & kEventLinkBadPacket)) log.record(kEventLinkBadPacket, 0.0);
    flags_ |= kEventLinkBadPacket;
  }
  const double age_s = clock_.time(age_ + 1);
  if (fresh) {
    if (flags_ & kEventLinkStale) {
      events |= kEventLinkRestored;
      log.record(kEventLinkRestored, clock_.time(age_));
    }
    age_ = 0;
    flags_ = 0;
    up_ = true;
    if (block_ && !clutch) block_ = false;
    return;
  }
  ++age_;
  if (!up_) return;  // nothing received yet (a delayed channel): nothing to supervise
  const auto raise = [&](std::uint32_t bit, bool cond) {
    if (!cond || (flags_ & bit)) return;
    flags_ |= bit;
    events |= bit;
    log.record(bit, age_s);
  };
  raise(kEventLinkStale, age_ > p_.stale_periods);
  if (age_ > p_.stop_misses) block_ = true;
  raise(kEventLinkStop, age_ > p_.stop_misses);
  raise(kEventLinkDisconnected, age_ > p_.disconnect_ticks);
}

}  // namespace teleop
