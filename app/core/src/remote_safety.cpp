#include "teleop/core/remote_safety.h"

namespace teleop {

RemoteSafety::State RemoteSafety::make_state(const Pose& robot_start) noexcept {
  State s;
  s.checks = SafetySupervisor::make_state(robot_start);
  return s;
}

bool RemoteSafety::apply_reset(State& s, std::uint32_t reset_epoch, const Pose& current) noexcept {
  const std::uint32_t ahead = reset_epoch - s.report.reset_epoch;  // serial (wraps)
  s.report.reset_epoch = reset_epoch;
  // Another master's sequence (a new master process over DDS starts at 0): adopted, nothing
  // cleared, so a new connection never clears a stop the operator did not reset.
  if (ahead == 0 || ahead > kResetWindow) return false;
  SafetySupervisor::reset(s.checks);
  SafetySupervisor::reset_reference(s.checks, current);
  s.checks.event_count = 0;  // the master logged the reset
  return true;
}

void RemoteSafety::apply_master_stop(State& s, std::uint8_t cause) noexcept {
  if (cause == 0 || cause >= static_cast<std::uint8_t>(SafetyCheck::kCount) || s.checks.stopped)
    return;
  s.checks.stopped = true;
  s.checks.stop_cause = static_cast<SafetyCheck>(cause);
}

void RemoteSafety::end_tick(State& s) noexcept {
  for (int i = 0; i < s.checks.event_count; ++i) {
    s.report.recent[s.report.count % SafetyReport::kSlots] =
        s.checks.events[static_cast<size_t>(i)];
    ++s.report.count;
  }
  s.report.stop_cause = s.checks.stopped ? static_cast<std::uint8_t>(s.checks.stop_cause) : 0;
}

}  // namespace teleop
