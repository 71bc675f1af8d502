#include "teleop/core/master_safety.h"

namespace teleop {

MasterSafety::State MasterSafety::make_state(const Pose& robot_start) noexcept {
  State s;
  s.checks = SafetySupervisor::make_state(robot_start);
  return s;
}

void MasterSafety::receive(State& s, const SafetyReport& r, bool remote_stop) noexcept {
  std::uint32_t fresh = r.count - s.remote_seen;  // unsigned: wraps like the counter
  if (fresh > static_cast<std::uint32_t>(SafetyReport::kSlots)) {
    s.remote_missed += fresh - SafetyReport::kSlots;
    fresh = SafetyReport::kSlots;
  }
  for (std::uint32_t i = r.count - fresh; i != r.count; ++i) {
    if (s.checks.event_count >= SafetySupervisor::State::kMaxEvents) break;
    s.checks.events[static_cast<size_t>(s.checks.event_count++)] =
        r.recent[i % SafetyReport::kSlots];
  }
  s.remote_seen = r.count;
  // A packet sent before the remote applied the newest reset still shows the old stop.
  if (remote_stop && r.reset_epoch == s.reset_epoch && !s.checks.stopped) {
    const bool known =
        r.stop_cause > 0 && r.stop_cause < static_cast<std::uint8_t>(SafetyCheck::kCount);
    s.checks.stopped = true;
    s.checks.stop_cause = known ? static_cast<SafetyCheck>(r.stop_cause) : SafetyCheck::kForceLimit;
  }
}

void MasterSafety::reset(State& s) noexcept {
  SafetySupervisor::reset(s.checks);
  ++s.reset_epoch;
}

}  // namespace teleop
