#pragma once
/// \file The remote side of the split loop: the interaction (admittance) controller, the safety
/// force check and the remote robot, stepped once per remote tick on the newest master packet.
/// Used in-process by the local link and by the `--role remote` server. step() is noexcept and
/// allocation-free.
#include <cstdint>
#include <memory>
#include <string>

#include "teleop/core/passivity.h"
#include "teleop/core/safety_supervisor.h"
#include "teleop/engine/remote_link.h"

namespace teleop {

/// Link-supervision thresholds shared by both sides (scenario `transport.supervision.*`).
struct SupervisionParams {
  int stale_periods = 3;       ///< older than this many periods: zero force / hold the reference
  int stop_misses = 20;        ///< more consecutive misses: controlled stop
  int disconnect_ticks = 200;  ///< no fresh sample for longer: disconnected
  /// Reads `transport.supervision.*` from the resolved transport section at `rate_hz`.
  static SupervisionParams from(const ParamValues& transport, int rate_hz);
};

/// Controller + safety + robot, fed by master packets.
class RemoteEndpoint {
 public:
  /// Borrows blocks and the safety supervisor's state owned elsewhere (the in-process Session,
  /// which calls SafetySupervisor::begin_tick and drains the events; the endpoint runs the
  /// remote-side checks: F/T sanity, force limit, protective hold, command checks).
  /// `passivity` is the remote port's scheme (tdpa: the reference is energy-limited).
  RemoteEndpoint(Controller& controller, Remote& remote, const SafetySupervisor::Params& safety,
                 SafetySupervisor::State& safety_state, const SupervisionParams& sup,
                 const Passivity::Params& passivity = {}) noexcept;
  /// Creates its own controller and remote from `scenario` (the remote server). Throws
  /// ScenarioError naming the section when a factory rejects its parameters.
  static std::unique_ptr<RemoteEndpoint> create(const Scenario& scenario,
                                                const BlockRegistry& registry,
                                                const std::string& resource_dir);
  ~RemoteEndpoint();

  /// The robot's state before the first step.
  void initial_state(RemoteState& out) const noexcept { out = state_; }
  /// One remote tick. `cmd` is the newest master packet that arrived this tick, or nullptr.
  /// Non-finite or out-of-range packets are dropped (counted in bad_packets()).
  void step(std::int64_t tick, const MasterPacket* cmd, RemotePacket& out) noexcept;

  /// Master packets dropped as implausible.
  std::int64_t bad_packets() const noexcept { return bad_; }
  /// True while in controlled stop (until the master re-engages).
  bool stopped() const noexcept { return stopped_; }
  /// The safety supervisor's state (the remote-side checks' latches and this tick's events).
  const SafetySupervisor::State& safety_state() const noexcept { return *safety_s_; }
  /// Ticks since the last accepted master packet.
  std::int64_t age() const noexcept { return age_; }
  /// The remote port's passivity books (tdpa).
  const Passivity::State& passivity_state() const noexcept { return pass_s_; }

 private:
  std::unique_ptr<Controller> own_controller_;
  std::unique_ptr<Remote> own_remote_;
  Controller* controller_;
  Remote* remote_;
  std::unique_ptr<SafetySupervisor::State> own_safety_;  ///< the server's own; else borrowed
  SafetySupervisor::Params safety_p_;
  SafetySupervisor::State* safety_s_;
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
  std::uint32_t safety_events_ = 0;  ///< own supervisor's events so far (RemotePacket field)
  std::uint8_t safety_check_ = 0;
  double safety_value_ = 0.0;
  Pose hold_;  ///< the robot's pose at the first command, held while not aligned
  Passivity::Params pass_p_;
  Passivity::State pass_s_;
  Vec3 raw_prev_ = Vec3::Zero();  ///< last raw F/T force in R_b (tdpa: brings f_x up to date)
  bool have_raw_ = false;
};

}  // namespace teleop
