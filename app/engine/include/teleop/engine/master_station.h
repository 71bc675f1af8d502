#pragma once
/// \file The master side of the split loop: the haptic device, the operator's teleop modes, the
/// 1:1 mapping and tremor filters, the force feedback, the master safety half, the master
/// passivity port and the contact classification of what the remote reports. A tick is two
/// halves around the link:
///   command(): read device -> teleop modes -> map -> filter -> reference limit -> MasterPacket
///   receive(): a fresh RemotePacket -> the remote's view, its safety events, bias check
///   render():  feedback -> passivity -> force caps -> write device -> contact -> TickRecord
/// Every step is noexcept and allocation-free; construction instantiates the blocks (and may
/// throw ScenarioError).
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "teleop/core/blocks.h"
#include "teleop/core/contact_classifier.h"
#include "teleop/core/mapping.h"
#include "teleop/core/master_safety.h"
#include "teleop/core/orientation_filter.h"
#include "teleop/core/passivity.h"
#include "teleop/core/teleop_modes.h"
#include "teleop/core/tremor_filter.h"
#include "teleop/engine/event_log.h"
#include "teleop/engine/fault_injection.h"
#include "teleop/engine/registry.h"
#include "teleop/engine/remote_link.h"
#include "teleop/engine/scenario.h"
#include "teleop/engine/tick_record.h"

namespace teleop {

/// Passivity figures of a run (metrics.json when passivity is on).
struct PassivitySummary {
  double min_e_obs = 0.0;         ///< lowest master observer energy (J)
  double e_diss = 0.0;            ///< total energy dissipated by the master controller (J)
  double min_e_obs_remote = 0.0;  ///< tdpa: lowest remote observer energy received (J)
  double e_diss_remote = 0.0;     ///< tdpa: total energy the remote controller withheld (J)
};

/// The operator's station: device, mapping, filters, feedback and the master safety half.
class MasterStation {
 public:
  /// Instantiates the device (wrapped with the device faults of `faults`) and the feedback, and
  /// configures the mapping, teleop modes, filters, contact classifier, master safety half and
  /// master passivity port of `scenario`. Events go to `log`. Throws ScenarioError.
  MasterStation(const Scenario& scenario, const BlockRegistry& registry,
                const std::string& resource_dir, const FaultPlan& faults, EventLog& log);
  ~MasterStation();
  MasterStation(const MasterStation&) = delete;
  MasterStation& operator=(const MasterStation&) = delete;

  /// Seats the mapping and the safety half at the remote's initial state (before tick 0).
  void start(const RemoteState& initial) noexcept;
  /// First half of tick `k`: reads the device, runs the operator's modes, mapping, filters and
  /// reference limit and fills `cmd` (seq, tick, pose, engagement, energy, safety). `blocked`:
  /// the link supervisor forces the engaged input off. ORs event bits into `events`.
  void command(std::int64_t k, bool blocked, std::uint32_t& events, MasterPacket& cmd) noexcept;
  /// A fresh, plausible remote packet: the remote's view, its safety report, the bias check.
  void receive(const RemotePacket& reply) noexcept;
  /// An implausible remote packet (its state is dropped): only its safety report, when that is
  /// plausible on its own, so a stop the remote latched on, e.g., a non-finite F/T reading still
  /// zeroes the rendered force at once.
  void receive_safety(const RemotePacket& reply) noexcept;
  /// Second half: shows the remote scene to the device's user, renders the force (when
  /// `feedback_ok`: the link is fresh enough and the remote did not stop this tick) through
  /// passivity and the force caps, writes the device, logs this tick's safety events, classifies
  /// the contact and fills `out` (all but tick, t and events). `fresh`: a packet arrived.
  void render(bool fresh, bool feedback_ok, const RemotePacket& reply, std::uint32_t& events,
              TickRecord& out) noexcept;
  /// Clears the latched safety faults (operator action, between ticks): the remote follows on
  /// the next command; the operator has to re-engage. Logs safety_reset.
  void reset_safety() noexcept;
  /// Replaces the teleop modes between two ticks (see Session::set_teleop).
  void set_teleop(const TeleopModes::Params& p) noexcept;
  /// Swaps `next` (a feedback that already took this one's state, Feedback::take_state) in
  /// between two ticks; `next` then holds the replaced one. No allocation.
  void swap_feedback(std::unique_ptr<Feedback>& next) noexcept;
  /// Raises event `bits` in the next tick's record (Session::apply_retune).
  void raise_events(std::uint32_t bits) noexcept { pending_events_ |= bits; }

  /// True when the last command was engaged.
  bool engaged() const noexcept { return engaged_; }
  /// The safety-checked device sample of the last tick.
  const DeviceSample& sample() const noexcept { return sample_; }
  /// The newest remote state and controller outputs received.
  const RemoteState& remote() const noexcept { return remote_; }
  const ControllerOutputs& ctrl() const noexcept { return ctrl_; }
  /// The device (live(), force_limit(), intended_strokes(), traits()).
  const Device& device() const noexcept { return *device_; }
  /// The force-feedback strategy in use.
  const Feedback& feedback() const noexcept { return *feedback_; }

  const SafetySupervisor::Params& safety_params() const noexcept { return safety_p_; }
  const MasterSafety::State& safety_state() const noexcept { return safety_s_; }
  const StylusMapping::Params& mapping_params() const noexcept { return mapping_p_; }
  const StylusMapping::State& mapping_state() const noexcept { return mapping_s_; }
  const TeleopModes::Params& teleop_params() const noexcept { return teleop_p_; }
  const TeleopModes::State& teleop_state() const noexcept { return teleop_s_; }
  const Passivity::Params& passivity_params() const noexcept { return pass_p_; }
  const Passivity::State& passivity_state() const noexcept { return pass_s_; }
  const PassivitySummary& passivity_summary() const noexcept { return pass_sum_; }
  /// The feedback's energy tank: the last and the lowest level (J); NaN without a tank.
  double tank_energy() const noexcept { return tank_J_; }
  double tank_min_energy() const noexcept { return tank_min_J_; }

 private:
  void note_device_error(std::uint32_t& events) noexcept;
  std::uint32_t drain_safety_events() noexcept;
  void step_passivity(bool fresh, const RemotePacket& reply, FeedbackOutputs& fout,
                      TickRecord& out) noexcept;

  EventLog& log_;
  std::unique_ptr<Device> device_;
  std::unique_ptr<Feedback> feedback_;
  StylusMapping::Params mapping_p_;
  StylusMapping::State mapping_s_;
  TeleopModes::Params teleop_p_;
  TeleopModes::State teleop_s_;
  std::uint32_t pending_events_ = 0;  ///< event bits raised between ticks (set_teleop)
  TremorFilter::Params filter_p_;
  TremorFilter::State pos_filter_s_;
  OrientationFilter::State rot_filter_s_;
  ContactClassifier::Params contact_p_;
  ContactClassifier::State contact_s_;
  SafetySupervisor::Params safety_p_;
  MasterSafety::State safety_s_;
  Passivity::Params pass_p_;
  Passivity::State pass_s_;

  DeviceSample sample_;
  RemoteState remote_;
  ControllerOutputs ctrl_;
  Vec3 p_h_ = Vec3::Zero();
  Quat q_h_ = Quat::Identity();
  bool engaged_ = false;
  std::uint32_t engage_epoch_ = 0;
  std::array<char, EventLog::kTextLength> last_device_error_{};  ///< "" after a valid sample
  Vec3 last_rendered_ = Vec3::Zero();  ///< force written to the device last tick
  double remote_e_obs_ = 0.0, remote_e_diss_ = 0.0;
  PassivitySummary pass_sum_;
  double tank_J_ = std::numeric_limits<double>::quiet_NaN();
  double tank_min_J_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace teleop
