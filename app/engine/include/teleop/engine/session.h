#pragma once
/// \file A teleoperation session: the blocks of one scenario wired into the tick
///   read device -> map -> filter -> control -> remote -> feedback -> write device
/// with the safety checks, contact classification and metrics. tick() is noexcept and does not
/// allocate; construction instantiates the blocks (and may throw ScenarioError).
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "teleop/core/blocks.h"
#include "teleop/core/clock.h"
#include "teleop/core/contact_classifier.h"
#include "teleop/core/mapping.h"
#include "teleop/core/orientation_filter.h"
#include "teleop/core/passivity.h"
#include "teleop/core/safety_supervisor.h"
#include "teleop/core/teleop_modes.h"
#include "teleop/core/tremor_filter.h"
#include "teleop/engine/fault_injection.h"
#include "teleop/engine/metrics.h"
#include "teleop/engine/registry.h"
#include "teleop/engine/remote_endpoint.h"
#include "teleop/engine/remote_link.h"
#include "teleop/engine/scenario.h"
#include "teleop/engine/tick_record.h"

namespace teleop {

/// How a run ended.
enum class Outcome { kRunning, kSuccess, kSafetyStop, kChalkBroken, kInterrupted };
/// "running", "success", "safety_stop", "chalk_broken", "interrupted".
const char* to_string(Outcome o) noexcept;

/// One safety/session event (kept in a fixed-size buffer; the writer turns it into JSON).
struct SessionEventRecord {
  std::int64_t tick = 0;
  std::uint32_t kind = 0;  ///< one RemoteEvent or SessionEvent bit
  double value = 0.0;      ///< e.g. the force that tripped a limit
  /// For safety kinds the SafetyCheck, for fault kinds the FaultKind; 0 otherwise.
  std::uint8_t detail = 0;
  /// 1 + the index of the event's text (Session::event_text), 0 when it has none.
  std::uint8_t text = 0;
};

/// Passivity figures of a run (metrics.json when passivity is on).
struct PassivitySummary {
  double min_e_obs = 0.0;         ///< lowest master observer energy (J)
  double e_diss = 0.0;            ///< total energy dissipated by the master controller (J)
  double min_e_obs_remote = 0.0;  ///< tdpa: lowest remote observer energy received (J)
  double e_diss_remote = 0.0;     ///< tdpa: total energy the remote controller withheld (J)
};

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
  /// The safety supervisor's parameters and state (faults latched, limits active).
  const SafetySupervisor::Params& safety_params() const noexcept { return safety_p_; }
  const SafetySupervisor::State& safety_state() const noexcept { return safety_s_; }
  /// The mapping's parameters and state (start offsets once engaged).
  const StylusMapping::Params& mapping_params() const noexcept { return mapping_p_; }
  const StylusMapping::State& mapping_state() const noexcept { return mapping_s_; }

  /// The operator's teleop modes (the `teleop:` section, or the last set_teleop()).
  const TeleopModes::Params& teleop_params() const noexcept { return teleop_p_; }
  /// Clutched / aligning / following, after the last tick.
  TeleopPhase teleop_phase() const noexcept { return teleop_s_.phase; }
  /// Replaces the teleop modes between two ticks (motion scale, locks, feedback scale, gate):
  /// re-anchors the scale and locks at the current pose (no jump) and logs a teleop_settings
  /// event (value: the motion scale) on the next tick.
  void set_teleop(const TeleopModes::Params& p) noexcept;
  /// A record of the state before the first tick (the robot's initial pose and joints, zero
  /// forces), for views shown before the run starts.
  void initial_record(TickRecord& out) const noexcept;

  /// Events so far (at most kMaxEvents; `events_dropped()` counts the rest).
  static constexpr int kMaxEvents = 4096;
  int event_count() const noexcept { return event_count_; }
  const SessionEventRecord& event(int i) const noexcept { return events_[static_cast<size_t>(i)]; }
  std::int64_t events_dropped() const noexcept { return events_dropped_; }
  /// The text of event `i` ("" when it has none): a device's own error text (device_error).
  const char* event_text(int i) const noexcept;
  /// Distinct event texts kept per run; later ones are logged without text.
  static constexpr int kMaxTexts = 32;
  /// True when the device is hardware moved in real time (Device::live()).
  bool live_device() const noexcept { return device_->live(); }

  /// The master <-> remote link (transport `local` or a registered one such as `dds`).
  const RemoteLink& link() const noexcept { return *link_; }
  /// Remote packets the master dropped as non-finite or out of range.
  std::int64_t link_bad_packets() const noexcept { return link_bad_; }
  /// Ticks since the last fresh remote packet (0 when it arrived this tick).
  std::int64_t link_age() const noexcept { return link_age_; }

  /// The master port's passivity parameters (mode kOff unless the scenario turns it on).
  const Passivity::Params& passivity_params() const noexcept { return pass_p_; }
  /// The master port's energy books.
  const Passivity::State& passivity_state() const noexcept { return pass_s_; }
  /// Lowest observer energies and total dissipation so far.
  const PassivitySummary& passivity_summary() const noexcept { return pass_sum_; }
  /// The feedback's energy tank (FeedbackOutputs::energy_tank_J): the last and the lowest
  /// level so far (J); NaN when the feedback has no tank.
  double tank_energy() const noexcept { return tank_J_; }
  double tank_min_energy() const noexcept { return tank_min_J_; }

 private:
  void record_event(std::uint32_t kind, double value, std::uint8_t detail = 0,
                    std::uint8_t text = 0) noexcept;
  /// Logs the device's error text once per new text (after an invalid sample).
  void note_device_error(std::uint32_t& events) noexcept;
  /// Moves the supervisor's events of this tick into the event buffer; returns their bits.
  std::uint32_t drain_safety_events() noexcept;
  /// Records the start and end of injected faults at tick `k`.
  std::uint32_t record_fault_events(std::int64_t k) noexcept;

  Scenario scenario_;
  TickClock clock_;
  std::unique_ptr<Device> device_;
  std::unique_ptr<Controller> controller_;
  std::unique_ptr<Feedback> feedback_;
  std::unique_ptr<Remote> remote_;
  StylusMapping::Params mapping_p_;
  StylusMapping::State mapping_s_;
  TremorFilter::Params filter_p_;
  TremorFilter::State pos_filter_s_;
  OrientationFilter::State rot_filter_s_;
  ContactClassifier::Params contact_p_;
  ContactClassifier::State contact_s_;
  SafetySupervisor::Params safety_p_;
  SafetySupervisor::State safety_s_;
  FaultPlan faults_;
  MetricsAccumulator metrics_;
  TeleopModes::Params teleop_p_;
  TeleopModes::State teleop_s_;
  std::uint32_t pending_events_ = 0;  ///< event bits raised between ticks (set_teleop)

  DeviceSample last_sample_;
  RemoteState remote_state_;
  ControllerOutputs ctrl_out_;
  Vec3 last_force_cmd_ = Vec3::Zero();
  Outcome outcome_ = Outcome::kRunning;
  std::int64_t next_tick_ = 0;
  std::int64_t total_ticks_ = 0;
  std::array<SessionEventRecord, kMaxEvents> events_{};
  int event_count_ = 0;
  std::int64_t events_dropped_ = 0;
  std::uint32_t latched_remote_events_ = 0;
  std::uint32_t remote_safety_seen_ = 0;  ///< a remote process's safety events logged so far
  std::vector<IntendedStroke> intended_;
  std::vector<DeviceTrait> traits_;
  using EventText = std::array<char, 160>;
  std::array<EventText, kMaxTexts> texts_{};
  int text_count_ = 0;
  EventText last_device_error_{};  ///< the device error logged last ("" after a valid sample)

  // Master <-> remote link (remote_link.h) and its supervision on the master side.
  void supervise_link(bool fresh, std::uint32_t& events) noexcept;
  std::unique_ptr<RemoteEndpoint> endpoint_;
  std::unique_ptr<RemoteLink> link_;
  SupervisionParams link_sup_;
  MasterPacket link_cmd_;
  RemotePacket link_reply_;
  std::uint32_t engage_epoch_ = 0;
  std::int64_t link_age_ = 0;
  std::int64_t link_bad_ = 0;
  std::uint32_t link_flags_ = 0;  ///< latched LinkEvent bits of the current outage
  bool link_block_ = false;       ///< after a controlled stop: engaged input forced off
  bool link_up_ = false;          ///< a remote packet arrived at least once

  // Time-domain passivity, master port (passivity.h); the remote port is in RemoteEndpoint.
  void step_passivity(bool fresh, FeedbackOutputs& fout, TickRecord& out) noexcept;
  Passivity::Params pass_p_;
  Passivity::State pass_s_;
  Vec3 last_rendered_ = Vec3::Zero();  ///< force written to the device last tick
  double remote_e_obs_ = 0.0, remote_e_diss_ = 0.0;
  PassivitySummary pass_sum_;
  double tank_J_ = std::numeric_limits<double>::quiet_NaN();
  double tank_min_J_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace teleop
