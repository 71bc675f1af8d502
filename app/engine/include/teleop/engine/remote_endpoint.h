#pragma once
/// \file The remote side of the split loop: the interaction (admittance) controller, the remote
/// safety half, the passivity port and the remote robot, stepped once per remote tick on the
/// newest master packet. It always owns them, whether the local link steps it in the master's
/// process or the `--role remote` server over DDS. step() is noexcept and allocation-free.
#include <cstdint>
#include <memory>
#include <string>

#include "teleop/core/passivity.h"
#include "teleop/core/remote_safety.h"
#include "teleop/engine/link_supervisor.h"
#include "teleop/engine/remote_link.h"

namespace teleop {

/// Controller + safety + robot, fed by master packets.
class RemoteEndpoint {
 public:
  /// Takes `controller` and `remote` (the robot, with any fault decorators already around it)
  /// and configures its safety half and passivity port from `safety` and `passivity`.
  RemoteEndpoint(std::unique_ptr<Controller> controller, std::unique_ptr<Remote> remote,
                 const SafetySupervisor::Params& safety, const SupervisionParams& sup,
                 const Passivity::Params& passivity = {});
  /// Creates the controller, the remote (wrapped with the scenario's remote faults), the safety
  /// half and the passivity port of `scenario`. Throws ScenarioError naming the section when a
  /// factory or a section rejects its parameters.
  static std::unique_ptr<RemoteEndpoint> create(const Scenario& scenario,
                                                const BlockRegistry& registry,
                                                const std::string& resource_dir);
  ~RemoteEndpoint();

  /// The robot's state before the first step.
  void initial_state(RemoteState& out) const noexcept { out = state_; }
  /// One remote tick. `cmd` is the newest master packet that arrived this tick, or nullptr.
  /// Non-finite or out-of-range packets are dropped (counted in bad_packets()).
  void step(std::int64_t tick, const MasterPacket* cmd, RemotePacket& out) noexcept;

  /// The interaction controller in use.
  const Controller& controller() const noexcept { return *controller_; }
  /// Swaps `next` (a controller that already took this one's state, Controller::take_state)
  /// in between two ticks; `next` then holds the replaced one. No allocation.
  void swap_controller(std::unique_ptr<Controller>& next) noexcept { controller_.swap(next); }
  /// Master packets dropped as implausible.
  std::int64_t bad_packets() const noexcept { return bad_; }
  /// True while in controlled stop (until the master re-engages).
  bool stopped() const noexcept { return stopped_; }
  /// The remote safety half's checks (latches and this tick's events).
  const SafetySupervisor::State& safety_state() const noexcept { return safety_s_.checks; }
  /// The remote safety half's report (what the master receives).
  const SafetyReport& safety_report() const noexcept { return safety_s_.report; }
  /// Ticks since the last accepted master packet.
  std::int64_t age() const noexcept { return age_; }
  /// The remote port's passivity books (tdpa).
  const Passivity::State& passivity_state() const noexcept { return pass_s_; }

 private:
  std::unique_ptr<Controller> controller_;
  std::unique_ptr<Remote> remote_;
  SafetySupervisor::Params safety_p_;
  RemoteSafety::State safety_s_;
  SupervisionParams sup_;
  RemoteState state_;
  ControllerOutputs ctrl_;
  MasterPacket last_;
  std::uint64_t seq_ = 0;
  std::int64_t age_ = 0;
  /// Reference velocity per master tick, from the last two commands: lost commands are bridged
  /// by extrapolating for up to stale_periods (first-order hold) instead of holding and then
  /// jumping, which jerked the arm (inertial F/T spikes of tens of newtons at 10 % loss).
  Vec3 p_h_rate_ = Vec3::Zero();
  std::int64_t bad_ = 0;
  bool have_master_ = false;
  bool stopped_ = false;
  /// False until an engaged command of the current epoch arrives: a remote (re)started under a
  /// master holds its own pose, not a reference the master computed for another robot.
  bool aligned_ = false;
  Pose hold_;  ///< the robot's pose at the first command, held while not aligned
  Passivity::Params pass_p_;
  Passivity::State pass_s_;
  Vec3 raw_prev_ = Vec3::Zero();  ///< last raw F/T force in R_b (tdpa: brings f_x up to date)
  bool have_raw_ = false;
};

}  // namespace teleop
