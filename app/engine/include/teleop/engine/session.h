#pragma once
/// \file A teleoperation session: a thin composition of the two sides of the split loop,
///   master command (master_station.h) -> link (local or dds) -> remote tick
///   (remote_endpoint.h, behind the link) -> master render
/// with the link supervision (link_supervisor.h), the event log (event_log.h), injected-fault
/// events, the run's outcome and metrics. tick() is noexcept and does not allocate;
/// construction instantiates the blocks (and may throw ScenarioError).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "teleop/core/clock.h"
#include "teleop/core/teleop_modes.h"
#include "teleop/engine/event_log.h"
#include "teleop/engine/fault_injection.h"
#include "teleop/engine/link_supervisor.h"
#include "teleop/engine/master_station.h"
#include "teleop/engine/metrics.h"
#include "teleop/engine/registry.h"
#include "teleop/engine/remote_link.h"
#include "teleop/engine/retune.h"
#include "teleop/engine/scenario.h"
#include "teleop/engine/tick_record.h"

namespace teleop {

/// How a run ended.
enum class Outcome { kRunning, kSuccess, kSafetyStop, kChalkBroken, kInterrupted };
/// "running", "success", "safety_stop", "chalk_broken", "interrupted".
const char* to_string(Outcome o) noexcept;

/// The blocks of one run and their wiring.
class Session {
 public:
  /// Instantiates every block of `scenario` from `registry`. Throws ScenarioError naming the
  /// section when a factory rejects its parameters.
  Session(const Scenario& scenario, const BlockRegistry& registry,
          const std::string& resource_dir = "");
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// Runs one tick and fills `out`. Does nothing once finished().
  void tick(TickRecord& out) noexcept;
  /// True when the duration is reached or the run stopped itself.
  bool finished() const noexcept {
    return outcome_ != Outcome::kRunning || next_tick_ >= total_ticks_;
  }
  /// Outcome so far (kSuccess once the duration is reached without a stop).
  Outcome outcome() const noexcept;
  /// Ends the run early (user interrupt); the outcome becomes kInterrupted.
  void interrupt() noexcept {
    if (outcome_ == Outcome::kRunning && next_tick_ < total_ticks_)
      outcome_ = Outcome::kInterrupted;
  }
  std::int64_t ticks_done() const noexcept { return next_tick_; }
  std::int64_t total_ticks() const noexcept { return total_ticks_; }
  const MetricsAccumulator& metrics() const noexcept { return metrics_; }
  const Scenario& scenario() const noexcept { return scenario_; }
  /// The strokes the device's user intends to write (empty when the device does not know).
  const std::vector<IntendedStroke>& intended_strokes() const noexcept { return intended_; }
  /// The traits of the (simulated) person at the device, drawn for this run (Device::traits()).
  const std::vector<DeviceTrait>& device_traits() const noexcept { return traits_; }
  /// Clears a latched protective stop or device fault (an explicit operator action): the run
  /// continues if its duration is not reached, the controller restarts at the measured pose and
  /// the operator has to re-engage. Records a safety_reset event.
  void reset_safety() noexcept;
  /// The master safety half's parameters and state (faults latched here or mirrored from the
  /// remote, limits active).
  const SafetySupervisor::Params& safety_params() const noexcept { return master_.safety_params(); }
  const MasterSafety::State& safety_state() const noexcept { return master_.safety_state(); }
  /// The mapping's parameters and state (start offsets once engaged).
  const StylusMapping::Params& mapping_params() const noexcept { return master_.mapping_params(); }
  const StylusMapping::State& mapping_state() const noexcept { return master_.mapping_state(); }
  /// The master side (device, mapping, filters, feedback, master safety half).
  const MasterStation& master() const noexcept { return master_; }

  /// The operator's teleop modes (the `teleop:` section, or the last set_teleop()).
  const TeleopModes::Params& teleop_params() const noexcept { return master_.teleop_params(); }
  /// Clutched / aligning / following, after the last tick.
  TeleopPhase teleop_phase() const noexcept { return master_.teleop_state().phase; }
  /// Replaces the teleop modes between two ticks (motion scale, locks, feedback scale, gate):
  /// re-anchors the scale and locks at the current pose (no jump) and logs a teleop_settings
  /// event (value: the motion scale) on the next tick.
  void set_teleop(const TeleopModes::Params& p) noexcept;
  /// Takes a live parameter change (prepare_retune() against scenario()) between two ticks:
  /// the new controller and feedback take the running blocks' state and replace them, time,
  /// the other blocks and the recording go on, scenario() becomes the edited one, and a
  /// params_retuned event (value: the number of keys, text: the keys) is logged at the next
  /// tick. `r` then holds the replaced blocks and scenario (destroy them off the loop thread
  /// when it matters). Returns false and changes nothing when `r` is not live or its blocks do
  /// not fit the running ones, or it was applied already. noexcept, no allocation.
  bool apply_retune(Retune& r) noexcept;
  /// prepare_retune(scenario(), edited, ...) and, when live, apply_retune(): for tests and
  /// headless use on the thread that ticks. Throws ScenarioError like prepare_retune().
  Retune retune(const Scenario& edited, const BlockRegistry& registry,
                const std::string& resource_dir = "");
  /// A record of the state before the first tick (the robot's initial pose and joints, zero
  /// forces), for views shown before the run starts.
  void initial_record(TickRecord& out) const noexcept;

  /// Events so far (at most kMaxEvents; `events_dropped()` counts the rest).
  static constexpr int kMaxEvents = EventLog::kMaxEvents;
  int event_count() const noexcept { return log_.count(); }
  const SessionEventRecord& event(int i) const noexcept { return log_.at(i); }
  std::int64_t events_dropped() const noexcept { return log_.dropped(); }
  /// The text of event `i` ("" when it has none): a device's own error text (device_error).
  const char* event_text(int i) const noexcept { return log_.text(i); }
  /// Distinct event texts kept per run; later ones are logged without text.
  static constexpr int kMaxTexts = EventLog::kMaxTexts;
  /// The event log.
  const EventLog& events() const noexcept { return log_; }
  /// True when the device is hardware moved in real time (Device::live()).
  bool live_device() const noexcept { return master_.device().live(); }

  /// The master <-> remote link (transport `local` or a registered one such as `dds`).
  const RemoteLink& link() const noexcept { return *link_; }
  /// Remote packets the master dropped as non-finite or out of range.
  std::int64_t link_bad_packets() const noexcept { return supervisor_.bad_packets(); }
  /// Ticks since the last fresh remote packet (0 when it arrived this tick).
  std::int64_t link_age() const noexcept { return supervisor_.age(); }
  /// The master's link watchdog.
  const LinkSupervisor& link_supervisor() const noexcept { return supervisor_; }

  /// The master port's passivity parameters (mode kOff unless the scenario turns it on).
  const Passivity::Params& passivity_params() const noexcept { return master_.passivity_params(); }
  /// The master port's energy books.
  const Passivity::State& passivity_state() const noexcept { return master_.passivity_state(); }
  /// Lowest observer energies and total dissipation so far.
  const PassivitySummary& passivity_summary() const noexcept { return master_.passivity_summary(); }
  /// The feedback's energy tank (FeedbackOutputs::energy_tank_J): the last and the lowest
  /// level so far (J); NaN when the feedback has no tank.
  double tank_energy() const noexcept { return master_.tank_energy(); }
  double tank_min_energy() const noexcept { return master_.tank_min_energy(); }

 private:
  /// Records the start and end of injected faults at tick `k`.
  std::uint32_t record_fault_events(std::int64_t k) noexcept;

  Scenario scenario_;
  TickClock clock_;
  FaultPlan faults_;
  EventLog log_;
  MasterStation master_;
  std::unique_ptr<RemoteLink> link_;
  LinkSupervisor supervisor_;
  MetricsAccumulator metrics_;
  MasterPacket cmd_;
  RemotePacket reply_;
  Outcome outcome_ = Outcome::kRunning;
  std::int64_t next_tick_ = 0;
  std::int64_t total_ticks_ = 0;
  std::uint32_t latched_remote_events_ = 0;
  std::vector<IntendedStroke> intended_;
  std::vector<DeviceTrait> traits_;
};

}  // namespace teleop
