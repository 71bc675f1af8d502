// The remote side of the split loop: safety checks, controller, robot.
#include "teleop/engine/remote_endpoint.h"

#include <algorithm>
#include <cmath>

#include "create_block.h"
#include "teleop/engine/fault_injection.h"
#include "teleop/engine/registry.h"
#include "teleop/engine/scenario.h"

namespace teleop {

RemoteEndpoint::RemoteEndpoint(std::unique_ptr<Controller> controller,
                               std::unique_ptr<Remote> remote,
                               const SafetySupervisor::Params& safety, const SupervisionParams& sup,
                               const Passivity::Params& passivity)
    : controller_(std::move(controller)),
      remote_(std::move(remote)),
      safety_p_(safety),
      sup_(sup),
      pass_p_(passivity) {
  remote_->initial_state(state_);
  controller_->reset(state_.ee);
  safety_s_ = RemoteSafety::make_state(state_.ee);
  ctrl_.p_d = ctrl_.p_c = state_.ee.p;
  ctrl_.q_c = state_.ee.q;
  last_.p_h = state_.ee.p;
  last_.q_h = state_.ee.q;
}

std::unique_ptr<RemoteEndpoint> RemoteEndpoint::create(const Scenario& sc,
                                                       const BlockRegistry& registry,
                                                       const std::string& resource_dir) {
  const BlockContext ctx = detail::block_context(sc, resource_dir);
  auto controller = detail::create_block<ControllerFactoryFn>(sc, registry, BlockKind::kController,
                                                              sc.controller, ctx);
  std::unique_ptr<Remote> remote =
      detail::create_block<RemoteFactoryFn>(sc, registry, BlockKind::kRemote, sc.remote, ctx);
  const FaultPlan faults = FaultPlan::configure(sc.faults, sc.rate_hz);
  if (faults.any()) remote = make_faulty_remote(std::move(remote), faults);
  SafetySupervisor::Params safety;
  try {
    safety = SafetySupervisor::configure(sc.safety, sc.rate_hz);
  } catch (const ConfigError& ex) {
    throw ScenarioError(sc.source_file, 0, 0, "safety", ex.what());
  }
  Passivity::Params passivity;
  try {
    passivity = Passivity::configure(sc.passivity, sc.rate_hz, Passivity::Side::kRemote);
  } catch (const ConfigError& ex) {
    throw ScenarioError(sc.source_file, 0, 0, "passivity", ex.what());
  }
  return std::make_unique<RemoteEndpoint>(std::move(controller), std::move(remote), safety,
                                          SupervisionParams::from(sc.transport, sc.rate_hz),
                                          passivity);
}

RemoteEndpoint::~RemoteEndpoint() = default;

void RemoteEndpoint::step(std::int64_t tick, const MasterPacket* cmd, RemotePacket& out) noexcept {
  if (cmd && !plausible(*cmd)) {
    ++bad_;
    cmd = nullptr;
  }
  // The operator's safety reset on the master clears this half too, before the tick's checks.
  if (cmd && RemoteSafety::apply_reset(safety_s_, cmd->safety_reset_epoch, state_.ee))
    controller_->reset(state_.ee);
  RemoteSafety::begin_tick(safety_s_);
  if (cmd) RemoteSafety::apply_master_stop(safety_s_, cmd->safety_stop);
  bool realign = false;
  if (cmd) {
    // A new engagement epoch re-aligns the controller and the command limiter on the measured
    // pose (nothing jumps).
    if (have_master_ ? cmd->engage_epoch != last_.engage_epoch : cmd->engage_epoch != 0) {
      controller_->reset(state_.ee);
      RemoteSafety::reset_reference(safety_s_, state_.ee);
      stopped_ = false;
      realign = true;
    }
    if (!have_master_) hold_ = state_.ee;
    if (cmd->engaged) aligned_ = true;
    Passivity::receive(pass_p_, pass_s_, cmd->energy_in);
    const std::int64_t ticks = cmd->send_tick - last_.send_tick;
    p_h_rate_ = have_master_ && !realign && cmd->engaged && ticks > 0
                    ? Vec3((cmd->p_h - last_.p_h) / static_cast<double>(ticks))
                    : Vec3::Zero();
    last_ = *cmd;
    have_master_ = true;
    age_ = 0;
  } else {
    ++age_;
  }
  // Stale master samples: keep the last reference (the controller holds it compliantly).
  if (have_master_ && age_ > sup_.stop_misses) stopped_ = true;
  const bool holding = age_ > sup_.stale_periods;
  if (stopped_) {
    // Controlled stop: the reference and the controller follow the held pose, so that the
    // command never drifts away from the robot and re-engaging starts from where it stands.
    last_.p_h = state_.ee.p;
    last_.q_h = state_.ee.q;
    controller_->reset(state_.ee);
  }

  // Safety supervisor, remote side: the F/T reading is checked first (sanity, force limit;
  // non-finite => last finite), then the command (non-finite => the last safe one as a whole,
  // workspace box, rate limit). A latched protective stop holds the robot.
  const double sensed = state_.sensor.force.norm();
  const Wrench sensor = RemoteSafety::check_sensor(safety_p_, safety_s_, state_.sensor);
  // Until aligned, the master's disengaged reference may belong to another robot (a remote
  // restarted mid-run): hold the pose this robot had when the master first reached it.
  const bool follow = aligned_ || !have_master_;
  // Passivity (tdpa): the reference step is limited to the energy the master sent. The exerted
  // force is the reaction on the tool, negated, brought up to this tick's reading: the
  // controller's compensated force of the last reading plus the change of the raw reading in
  // R_b (a tool-weight compensation is a constant offset in R_b, so it cancels in the change).
  const auto bridged = static_cast<double>(std::min<std::int64_t>(age_, sup_.stale_periods));
  Vec3 p_ref = follow ? Vec3(last_.p_h + (stopped_ ? 0.0 : bridged) * p_h_rate_) : hold_.p;
  if (pass_p_.mode == Passivity::Mode::kTdpa) {
    const Vec3 raw_base = state_.ee.q * sensor.force;
    if (!have_raw_) raw_prev_ = raw_base;
    const Vec3 f_exerted = -(ctrl_.force_base + (raw_base - raw_prev_));
    raw_prev_ = raw_base;
    have_raw_ = true;
    if (stopped_ || realign || !follow) {
      Passivity::realign(pass_s_, p_ref);
    } else {
      p_ref = Passivity::step_remote(pass_p_, pass_s_, p_ref, f_exerted);
    }
  }
  ControllerInputs cin{p_ref, follow ? last_.q_h : hold_.q, sensor, state_.ee.q};
  controller_->step(cin, ctrl_);
  const bool stop = RemoteSafety::hold(safety_s_);
  const Pose safe_cmd =
      RemoteSafety::check_command(safety_p_, safety_s_, ctrl_.p_c, ctrl_.q_c, state_.ee);
  RemoteCommand rc{safe_cmd, stop || stopped_};
  remote_->step(rc, state_);

  out.seq = ++seq_;
  out.master_seq = have_master_ ? last_.seq : 0;
  out.send_tick = tick;
  out.master_send_time_ns = last_.send_time_ns;
  out.ctrl = ctrl_;
  out.state = state_;
  out.sensed_force = sensed;
  out.safety_stop = stop;
  out.status = (holding ? kRemoteHolding : 0u) | (stopped_ ? kRemoteStopped : 0u);
  RemoteSafety::end_tick(safety_s_);
  out.safety = safety_s_.report;
  out.energy_in = pass_s_.e_in;
  out.energy_obs = Passivity::observed(pass_s_);
  out.energy_diss = pass_s_.e_diss;
}

}  // namespace teleop
