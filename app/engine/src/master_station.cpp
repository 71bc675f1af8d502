// The master side of the split loop: device, teleop modes, mapping, filters, feedback, master
// safety half and passivity port.
#include "teleop/engine/master_station.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "create_block.h"

namespace teleop {

namespace {

V3 v3(const Vec3& v) noexcept { return {v.x(), v.y(), v.z()}; }
std::array<double, 4> q4(const Quat& q) noexcept { return {q.x(), q.y(), q.z(), q.w()}; }

// The session event a safety check is logged as.
std::uint32_t session_event_of(SafetyCheck c) noexcept {
  switch (c) {
    case SafetyCheck::kDeviceNonFinite:
    case SafetyCheck::kDeviceStale:
    case SafetyCheck::kDeviceRecovered:
      return kEventDeviceFault;
    case SafetyCheck::kRemoteStale:
    case SafetyCheck::kCommandNonFinite:
      return kEventCommandRejected;
    case SafetyCheck::kWorkspace:
    case SafetyCheck::kReferenceRate:
    case SafetyCheck::kCommandRate:
      return kEventPoseLimited;
    case SafetyCheck::kForceCap:
    case SafetyCheck::kForceRate:
      return kEventForceLimited;
    case SafetyCheck::kReset:
      return kEventSafetyReset;
    default:
      return is_protective_stop(c) ? kEventSafetyStop : 0u;
  }
}

// Runs `configure` and turns its ConfigError into a ScenarioError naming `section`.
template <typename F>
auto configured(const Scenario& sc, const char* section, F&& configure) {
  try {
    return configure();
  } catch (const ConfigError& ex) {
    throw ScenarioError(sc.source_file, 0, 0, section, ex.what());
  }
}

}  // namespace

MasterStation::MasterStation(const Scenario& sc, const BlockRegistry& registry,
                             const std::string& resource_dir, const FaultPlan& faults,
                             EventLog& log)
    : log_(log) {
  const BlockContext ctx = detail::block_context(sc, resource_dir);
  device_ = detail::create_block<DeviceFactoryFn>(sc, registry, BlockKind::kDevice, sc.device, ctx);
  feedback_ =
      detail::create_block<FeedbackFactoryFn>(sc, registry, BlockKind::kFeedback, sc.feedback, ctx);
  if (faults.any()) device_ = make_faulty_device(std::move(device_), faults);
  mapping_p_ = StylusMapping::configure(sc.mapping);
  teleop_p_ =
      configured(sc, "teleop", [&] { return TeleopModes::configure(sc.teleop, sc.rate_hz); });
  teleop_s_ = TeleopModes::make_state();
  filter_p_ = TremorFilter::configure(sc.filter);
  pos_filter_s_ = TremorFilter::make_state(filter_p_);
  rot_filter_s_ = OrientationFilter::make_state(filter_p_);
  contact_p_ = ContactClassifier::configure(sc.contact, sc.rate_hz);
  safety_p_ =
      configured(sc, "safety", [&] { return SafetySupervisor::configure(sc.safety, sc.rate_hz); });
  // The rendered-force cap holds the device's own peak force too, whatever the feedback does.
  safety_p_.render_force_limit = std::min(safety_p_.render_force_limit, device_->force_limit());
  // Time-domain passivity (off by default: nothing below runs and the logs are unchanged).
  pass_p_ = configured(sc, "passivity", [&] {
    return Passivity::configure(sc.passivity, sc.rate_hz, Passivity::Side::kMaster);
  });
}

MasterStation::~MasterStation() = default;

void MasterStation::start(const RemoteState& initial) noexcept {
  remote_ = initial;
  mapping_s_ = StylusMapping::make_state(initial.ee);
  safety_s_ = MasterSafety::make_state(initial.ee);
  ctrl_.p_d = ctrl_.p_c = initial.ee.p;
  ctrl_.q_c = initial.ee.q;
}

void MasterStation::note_device_error(std::uint32_t& events) noexcept {
  const char* text = device_->error_text();
  if (text == nullptr || text[0] == '\0') return;
  const size_t n = last_device_error_.size() - 1;
  if (std::strncmp(text, last_device_error_.data(), n) == 0) return;  // already logged
  last_device_error_.fill('\0');
  std::strncpy(last_device_error_.data(), text, n);
  const std::uint8_t index = log_.add_text(last_device_error_.data());
  log_.record(kEventDeviceFault, 0.0, static_cast<std::uint8_t>(SafetyCheck::kDeviceError), index);
  events |= kEventDeviceFault;
}

std::uint32_t MasterStation::drain_safety_events() noexcept {
  std::uint32_t bits = 0;
  SafetySupervisor::State& s = safety_s_.checks;
  for (int i = 0; i < s.event_count; ++i) {
    const SafetySupervisor::Event& e = s.events[static_cast<size_t>(i)];
    const std::uint32_t kind = session_event_of(e.check);
    bits |= kind;
    log_.record(kind, e.value, static_cast<std::uint8_t>(e.check));
  }
  s.event_count = 0;
  return bits;
}

void MasterStation::reset_safety() noexcept {
  MasterSafety::reset(safety_s_);
  MasterSafety::reset_reference(safety_s_, remote_.ee);
  mapping_s_.engaged = false;  // the operator re-engages: the offsets are captured anew
  drain_safety_events();
}

void MasterStation::set_teleop(const TeleopModes::Params& p) noexcept {
  teleop_p_ = p;
  TeleopModes::rebase(teleop_s_);
  pending_events_ |= kEventTeleopSettings;
  log_.record(kEventTeleopSettings, p.motion_scale);
}

void MasterStation::swap_feedback(std::unique_ptr<Feedback>& next) noexcept {
  feedback_.swap(next);
}

void MasterStation::command(std::int64_t k, bool blocked, std::uint32_t& events,
                            MasterPacket& cmd) noexcept {
  MasterSafety::begin_tick(safety_s_);
  // 1. Read the device. The supervisor replaces a stale or non-finite sample by the last good
  // one and opens the clutch while its device watchdog fault is latched.
  DeviceSample raw;
  device_->read(k, raw);
  if (!raw.valid) {
    note_device_error(events);  // the device's own reason (e.g. the SDK's error text), once
  } else {
    last_device_error_[0] = '\0';
  }
  bool sample_ok = false;
  sample_ = MasterSafety::check_device(safety_p_, safety_s_, raw, sample_ok);
  if (!sample_ok) events |= kEventInvalidSample;

  // 2. Haptic controller: operator modes (scale, locks, alignment gate; a pass-through when
  // neutral), 1:1 mapping and tremor filters.
  events |= pending_events_;
  pending_events_ = 0;
  const TeleopModes::Inputs tin{sample_.stylus, sample_.engaged && !blocked, remote_.ee,
                                mapping_p_.R_hb_to_rb};
  TeleopModes::Outputs tout;
  TeleopModes::step(teleop_p_, teleop_s_, tin, tout);
  if (tout.just_aligned) {
    events |= kEventAligned;
    log_.record(kEventAligned, teleop_s_.align_error);
  }
  StylusMapping::Inputs min{tout.stylus, tout.engaged, remote_.ee};
  StylusMapping::Outputs mout;
  StylusMapping::step(mapping_p_, mapping_s_, min, mout);
  if (tout.hold_orientation) mout.target.q = tout.hold_q;  // aligning: rate-limited catch-up
  if (mout.just_engaged) {
    TremorFilter::reset(pos_filter_s_);
    OrientationFilter::reset(rot_filter_s_);
    ++engage_epoch_;  // the remote re-aligns its controller and command limiter on the epoch
    feedback_->reset();
    MasterSafety::reset_reference(safety_s_, remote_.ee);
    events |= kEventEngaged;
    log_.record(kEventEngaged, 0.0);
  }
  // While disengaged the mapping holds its last target, so the robot stays under admittance
  // control around a fixed reference (compliant hold) and the force is still measured.
  p_h_ = TremorFilter::step(filter_p_, pos_filter_s_, mout.target.p);
  q_h_ = OrientationFilter::step(filter_p_, rot_filter_s_, mout.target.q);
  MasterSafety::limit_reference(safety_p_, safety_s_, p_h_, q_h_);
  engaged_ = mout.engaged;

  cmd.seq = static_cast<std::uint64_t>(k) + 1;
  cmd.send_tick = k;
  cmd.p_h = p_h_;
  cmd.q_h = q_h_;
  cmd.engaged = engaged_;
  cmd.engage_epoch = engage_epoch_;
  if (pass_p_.mode == Passivity::Mode::kTdpa) cmd.energy_in = pass_s_.e_in;
  cmd.safety_stop = MasterSafety::stop_request(safety_s_);
  cmd.safety_reset_epoch = safety_s_.reset_epoch;
}

void MasterStation::receive(const RemotePacket& reply) noexcept {
  ctrl_ = reply.ctrl;
  remote_ = reply.state;
  // The remote half's events first: in the tick they precede the master's bias check.
  MasterSafety::receive(safety_s_, reply.safety, reply.safety_stop);
  MasterSafety::check_bias(safety_p_, safety_s_, ctrl_.force_base, contact_s_.in_contact);
}

void MasterStation::receive_safety(const RemotePacket& reply) noexcept {
  if (plausible(reply.safety)) MasterSafety::receive(safety_s_, reply.safety, reply.safety_stop);
}

void MasterStation::render(bool fresh, bool feedback_ok, const RemotePacket& reply,
                           std::uint32_t& events, TickRecord& out) noexcept {
  // The operator's view of the remote scene (a camera: the latest state that arrived).
  device_->observe({remote_.in_contact, remote_.tip_surface});

  // 6. Force feedback, then 7. write the device.
  FeedbackOutputs fout;
  if (engaged_ && feedback_ok) {
    FeedbackInputs fin;
    fin.force_ee = ctrl_.force_ee;
    fin.q_e = remote_.ee.q;
    fin.p_h = p_h_;
    fin.p_c = ctrl_.p_c;
    fin.error_rate_ee = ctrl_.error_rate_ee;
    fin.R_rb_to_hb = mapping_p_.R_hb_to_rb.transpose();
    fin.device_force_limit = device_->force_limit();
    fin.p_d = ctrl_.p_d;
    fin.saturated = ctrl_.saturated;
    feedback_->step(fin, fout);
    if (std::isfinite(fout.energy_tank_J)) {  // a feedback with an energy tank (scenario D)
      tank_J_ = fout.energy_tank_J;
      tank_min_J_ = std::isfinite(tank_min_J_) ? std::min(tank_min_J_, tank_J_) : tank_J_;
    }
    fout.force_device = TeleopModes::scale_force(teleop_p_, fout.force_device);
  }
  // Passivity sits between the feedback and the safety caps: the controller's damper is part of
  // the force the caps bound, and the observer books the force actually rendered.
  if (pass_p_.mode != Passivity::Mode::kOff) step_passivity(fresh, reply, fout, out);
  fout.force_device = MasterSafety::limit_force(safety_p_, safety_s_, fout.force_device);
  last_rendered_ = fout.force_device;
  device_->write(fout.force_device);
  events |= drain_safety_events();  // both halves' events of this tick to the audit log

  const ContactState cs =
      ContactClassifier::step(contact_p_, contact_s_, ctrl_.force_base, ctrl_.saturated);

  out.stylus = v3(sample_.stylus.p);
  out.p_h = v3(p_h_);
  out.p_d = v3(ctrl_.p_d);
  out.p_c = v3(ctrl_.p_c);
  out.p_ee = v3(remote_.ee.p);
  out.f_e = v3(ctrl_.force_base);
  out.f_ee = v3(ctrl_.force_ee);
  out.f_h = v3(fout.force_device);
  out.tip_surface = v3(remote_.tip_surface);
  out.normal_force = remote_.normal_force;
  out.joints = remote_.joint_positions;
  out.joint_count = static_cast<std::uint8_t>(remote_.joint_count);
  for (int j = 0; j < 3; ++j)
    out.sat[static_cast<size_t>(j)] = ctrl_.saturated[static_cast<size_t>(j)];
  out.contact_state = static_cast<std::uint8_t>(cs);
  out.engaged = engaged_;
  out.stylus_q = q4(sample_.stylus.q);
  out.q_ee = q4(remote_.ee.q);
  out.q_c = q4(ctrl_.q_c);
  out.m_ee = v3(remote_.sensor.torque);
  out.tank_J = std::isfinite(tank_J_) ? tank_J_ : 0.0;
  out.teleop_phase = static_cast<std::uint8_t>(teleop_s_.phase);
  out.align_error = teleop_s_.align_error;
}

// Master port of the passivity scheme: the remote's input energy (tdpa) raises the budget, the
// observer books the last tick, the controller damps the candidate force if needed.
void MasterStation::step_passivity(bool fresh, const RemotePacket& reply, FeedbackOutputs& fout,
                                   TickRecord& out) noexcept {
  if (fresh) {
    Passivity::receive(pass_p_, pass_s_, reply.energy_in);
    remote_e_obs_ = reply.energy_obs;
    remote_e_diss_ = reply.energy_diss;
  }
  fout.force_device = Passivity::step_master(pass_p_, pass_s_,
                                             {sample_.stylus.p, last_rendered_, fout.force_device});
  out.e_in = pass_s_.e_in;
  out.e_out = pass_s_.e_out;
  out.e_obs = Passivity::observed(pass_s_);
  out.e_diss = pass_s_.e_diss;
  out.alpha = pass_s_.alpha;
  out.e_obs_remote = remote_e_obs_;
  out.e_diss_remote = remote_e_diss_;
  pass_sum_.min_e_obs = std::min(pass_sum_.min_e_obs, out.e_obs);
  pass_sum_.e_diss = out.e_diss;
  pass_sum_.min_e_obs_remote = std::min(pass_sum_.min_e_obs_remote, remote_e_obs_);
  pass_sum_.e_diss_remote = remote_e_diss_;
}

}  // namespace teleop
