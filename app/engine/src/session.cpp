#include "teleop/engine/session.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "create_block.h"
#include "teleop/engine/local_link.h"

namespace teleop {

const char* to_string(Outcome o) noexcept {
  switch (o) {
    case Outcome::kRunning:
      return "running";
    case Outcome::kSuccess:
      return "success";
    case Outcome::kSafetyStop:
      return "safety_stop";
    case Outcome::kChalkBroken:
      return "chalk_broken";
    case Outcome::kInterrupted:
      return "interrupted";
  }
  return "?";
}

namespace {

V3 v3(const Vec3& v) noexcept { return {v.x(), v.y(), v.z()}; }
std::array<double, 4> q4(const Quat& q) noexcept { return {q.x(), q.y(), q.z(), q.w()}; }

}  // namespace

Session::Session(const Scenario& scenario, const BlockRegistry& registry,
                 const std::string& resource_dir)
    : scenario_(scenario), clock_{scenario.rate_hz} {
  BlockContext ctx;
  ctx.rate_hz = scenario.rate_hz;
  ctx.seed = scenario.seed;
  ctx.scenario_dir = scenario.base_dir;
  ctx.duration_s = scenario.duration;
  ctx.resource_dir = resource_dir;
  device_ = detail::create_block<DeviceFactoryFn>(scenario, registry, BlockKind::kDevice,
                                                  scenario.device, ctx);
  feedback_ = detail::create_block<FeedbackFactoryFn>(scenario, registry, BlockKind::kFeedback,
                                                      scenario.feedback, ctx);
  // The robot side runs here only with the in-process link; over a network transport it is the
  // remote server's (the master then never builds, e.g., a Simbody arm it would not step).
  const bool in_process = scenario.transport.text("plugin") == "local";
  if (in_process) {
    controller_ = detail::create_block<ControllerFactoryFn>(
        scenario, registry, BlockKind::kController, scenario.controller, ctx);
    remote_ = detail::create_block<RemoteFactoryFn>(scenario, registry, BlockKind::kRemote,
                                                    scenario.remote, ctx);
  }
  faults_ = FaultPlan::configure(scenario.faults, scenario.rate_hz);
  if (faults_.any()) {  // fault injection (tests): decorators around the real blocks
    device_ = make_faulty_device(std::move(device_), faults_);
    if (remote_) remote_ = make_faulty_remote(std::move(remote_), faults_);
  }
  intended_ = device_->intended_strokes();
  traits_ = device_->traits();

  mapping_p_ = StylusMapping::configure(scenario.mapping);
  try {
    teleop_p_ = TeleopModes::configure(scenario.teleop, scenario.rate_hz);
  } catch (const ConfigError& ex) {
    throw ScenarioError(scenario.source_file, 0, 0, "teleop", ex.what());
  }
  teleop_s_ = TeleopModes::make_state();
  filter_p_ = TremorFilter::configure(scenario.filter);
  pos_filter_s_ = TremorFilter::make_state(filter_p_);
  rot_filter_s_ = OrientationFilter::make_state(filter_p_);
  contact_p_ = ContactClassifier::configure(scenario.contact, scenario.rate_hz);
  try {
    safety_p_ = SafetySupervisor::configure(scenario.safety, scenario.rate_hz);
  } catch (const ConfigError& ex) {
    throw ScenarioError(scenario.source_file, 0, 0, "safety", ex.what());
  }
  // The rendered-force cap holds the device's own peak force too, whatever the feedback does.
  safety_p_.render_force_limit = std::min(safety_p_.render_force_limit, device_->force_limit());
  MetricsConfig mc;
  mc.human_mean_N = scenario.metrics.scalar("human_mean_N");
  mc.human_peak_N = scenario.metrics.scalar("human_peak_N");
  mc.axis = scenario.metrics.text("axis")[0] - 'x';
  metrics_ = MetricsAccumulator(mc);

  // Time-domain passivity (off by default: nothing below runs and the logs are unchanged).
  Passivity::Params remote_pass;
  try {
    pass_p_ = Passivity::configure(scenario.passivity, scenario.rate_hz, Passivity::Side::kMaster);
    remote_pass =
        Passivity::configure(scenario.passivity, scenario.rate_hz, Passivity::Side::kRemote);
  } catch (const ConfigError& ex) {
    throw ScenarioError(scenario.source_file, 0, 0, "passivity", ex.what());
  }

  // The master <-> remote link: in process by default, or a transport from the registry (dds).
  link_sup_ = SupervisionParams::from(scenario.transport, scenario.rate_hz);
  const std::string& transport = scenario.transport.text("plugin");
  if (in_process) {
    endpoint_ = std::make_unique<RemoteEndpoint>(*controller_, *remote_, safety_p_, safety_s_,
                                                 link_sup_, remote_pass);
    link_ = std::make_unique<LocalLink>(
        *endpoint_, channel_params(scenario.transport, scenario.rate_hz, true),
        channel_params(scenario.transport, scenario.rate_hz, false), scenario.seed);
  } else if (const BlockRegistry::Entry* e = registry.find(BlockKind::kTransport, transport)) {
    link_ = std::get<TransportFactoryFn>(e->factory)(scenario, {&registry, resource_dir});
  } else {
    throw ScenarioError(scenario.source_file, 0, 0, "transport.plugin",
                        "transport '" + transport + "' is not available in this program");
  }
  link_->initial_state(remote_state_);
  mapping_s_ = StylusMapping::make_state(remote_state_.ee);
  safety_s_ = SafetySupervisor::make_state(remote_state_.ee);
  if (controller_) controller_->reset(remote_state_.ee);
  ctrl_out_.p_d = ctrl_out_.p_c = remote_state_.ee.p;
  ctrl_out_.q_c = remote_state_.ee.q;
  total_ticks_ = clock_.ticks(scenario.duration);
}

Session::~Session() = default;

Outcome Session::outcome() const noexcept {
  if (outcome_ != Outcome::kRunning) return outcome_;
  return next_tick_ >= total_ticks_ ? Outcome::kSuccess : Outcome::kRunning;
}

void Session::record_event(std::uint32_t kind, double value, std::uint8_t detail,
                           std::uint8_t text) noexcept {
  if (event_count_ >= kMaxEvents) {
    ++events_dropped_;
    return;
  }
  events_[static_cast<size_t>(event_count_++)] = {next_tick_, kind, value, detail, text};
}

const char* Session::event_text(int i) const noexcept {
  const int t = events_[static_cast<size_t>(i)].text;
  return t > 0 && t <= text_count_ ? texts_[static_cast<size_t>(t - 1)].data() : "";
}

void Session::note_device_error(std::uint32_t& events) noexcept {
  const char* text = device_->error_text();
  if (text == nullptr || text[0] == '\0') return;
  const size_t n = last_device_error_.size() - 1;
  if (std::strncmp(text, last_device_error_.data(), n) == 0) return;  // already logged
  last_device_error_.fill('\0');
  std::strncpy(last_device_error_.data(), text, n);
  std::uint8_t index = 0;
  if (text_count_ < kMaxTexts) {
    texts_[static_cast<size_t>(text_count_)] = last_device_error_;
    index = static_cast<std::uint8_t>(++text_count_);
  }
  record_event(kEventDeviceFault, 0.0, static_cast<std::uint8_t>(SafetyCheck::kDeviceError), index);
  events |= kEventDeviceFault;
}

namespace {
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
}  // namespace

std::uint32_t Session::drain_safety_events() noexcept {
  std::uint32_t bits = 0;
  for (int i = 0; i < safety_s_.event_count; ++i) {
    const SafetySupervisor::Event& e = safety_s_.events[static_cast<size_t>(i)];
    const std::uint32_t kind = session_event_of(e.check);
    bits |= kind;
    record_event(kind, e.value, static_cast<std::uint8_t>(e.check));
  }
  safety_s_.event_count = 0;
  return bits;
}

std::uint32_t Session::record_fault_events(std::int64_t k) noexcept {
  std::uint32_t bits = 0;
  for (int i = 0; i < static_cast<int>(FaultKind::kCount); ++i) {
    const auto f = static_cast<FaultKind>(i);
    if (faults_.end(f) <= faults_.begin(f)) continue;
    const auto d = static_cast<std::uint8_t>(i);
    const double seconds = clock_.time(faults_.end(f) - faults_.begin(f));
    if (k == faults_.begin(f)) {
      record_event(kEventFaultStart, seconds, d);
      bits |= kEventFaultStart;
    }
    if (k == faults_.end(f)) {
      record_event(kEventFaultEnd, seconds, d);
      bits |= kEventFaultEnd;
    }
  }
  return bits;
}

void Session::reset_safety() noexcept {
  SafetySupervisor::reset(safety_s_);
  SafetySupervisor::reset_reference(safety_s_, remote_state_.ee);
  if (controller_) controller_->reset(remote_state_.ee);
  mapping_s_.engaged = false;  // the operator re-engages: the offsets are captured anew
  if (outcome_ == Outcome::kSafetyStop) outcome_ = Outcome::kRunning;
  drain_safety_events();
}

void Session::set_teleop(const TeleopModes::Params& p) noexcept {
  teleop_p_ = p;
  TeleopModes::rebase(teleop_s_);
  pending_events_ |= kEventTeleopSettings;
  record_event(kEventTeleopSettings, p.motion_scale);
}

void Session::initial_record(TickRecord& out) const noexcept {
  out = TickRecord{};
  out.t = clock_.time(next_tick_);
  out.tick = next_tick_;
  out.p_ee = out.p_h = out.p_d = out.p_c = v3(remote_state_.ee.p);
  out.q_ee = out.q_c = q4(remote_state_.ee.q);
  out.stylus = v3(last_sample_.stylus.p);
  out.tip_surface = v3(remote_state_.tip_surface);
  out.joints = remote_state_.joint_positions;
  out.joint_count = static_cast<std::uint8_t>(remote_state_.joint_count);
}

void Session::tick(TickRecord& out) noexcept {
  if (finished()) return;
  const std::int64_t k = next_tick_;
  std::uint32_t events = faults_.any() ? record_fault_events(k) : 0u;
  SafetySupervisor::begin_tick(safety_s_);  // safety

  // 1. Read the device. The supervisor replaces a stale or non-finite sample by the last good
  // one and opens the clutch while its device watchdog fault is latched.
  DeviceSample sample;
  device_->read(k, sample);
  if (!sample.valid) {
    note_device_error(events);  // the device's own reason (e.g. the SDK's error text), once
  } else {
    last_device_error_[0] = '\0';
  }
  bool sample_ok = false;
  last_sample_ = SafetySupervisor::check_device(safety_p_, safety_s_, sample, sample_ok);  // safety
  if (!sample_ok) events |= kEventInvalidSample;

  // 2. Haptic controller: operator modes (scale, locks, alignment gate; a pass-through when
  // neutral), 1:1 mapping and tremor filters.
  events |= pending_events_;
  pending_events_ = 0;
  const TeleopModes::Inputs tin{last_sample_.stylus, last_sample_.engaged && !link_block_,
                                remote_state_.ee, mapping_p_.R_hb_to_rb};
  TeleopModes::Outputs tout;
  TeleopModes::step(teleop_p_, teleop_s_, tin, tout);
  if (tout.just_aligned) {
    events |= kEventAligned;
    record_event(kEventAligned, teleop_s_.align_error);
  }
  StylusMapping::Inputs min{tout.stylus, tout.engaged, remote_state_.ee};
  StylusMapping::Outputs mout;
  StylusMapping::step(mapping_p_, mapping_s_, min, mout);
  if (tout.hold_orientation) mout.target.q = tout.hold_q;  // aligning: rate-limited catch-up
  if (mout.just_engaged) {
    TremorFilter::reset(pos_filter_s_);
    OrientationFilter::reset(rot_filter_s_);
    ++engage_epoch_;  // the remote re-aligns its controller on the new epoch
    feedback_->reset();
    SafetySupervisor::reset_reference(safety_s_, remote_state_.ee);  // safety
    events |= kEventEngaged;
    record_event(kEventEngaged, 0.0);
  }
  // While disengaged the mapping holds its last target, so the robot stays under admittance
  // control around a fixed reference (compliant hold) and the force is still measured.
  Vec3 p_h = TremorFilter::step(filter_p_, pos_filter_s_, mout.target.p);
  Quat q_h = OrientationFilter::step(filter_p_, rot_filter_s_, mout.target.q);
  SafetySupervisor::limit_reference(safety_p_, safety_s_, p_h, q_h);  // safety
  // 3.-5. Remote side, through the link (remote_endpoint.cpp): the supervisor's F/T checks,
  // the interaction controller on the sensor reading taken at the start of the tick, the
  // protective hold and command checks, the remote robot step.
  link_cmd_.seq = static_cast<std::uint64_t>(k) + 1;
  link_cmd_.send_tick = k;
  link_cmd_.p_h = p_h;
  link_cmd_.q_h = q_h;
  link_cmd_.engaged = mout.engaged;
  link_cmd_.engage_epoch = engage_epoch_;
  if (pass_p_.mode == Passivity::Mode::kTdpa) link_cmd_.energy_in = pass_s_.e_in;
  bool fresh = link_->exchange(k, link_cmd_, link_reply_);
  if (fresh && !plausible(link_reply_)) {
    fresh = false;
    ++link_bad_;
    events |= kEventLinkBadPacket;
  }
  supervise_link(fresh, events);
  int activations = 0;
  bool stop = false;
  std::uint32_t remote_events = 0;
  if (fresh) {
    ctrl_out_ = link_reply_.ctrl;
    remote_state_ = link_reply_.state;
    activations = ctrl_out_.activations;
    stop = link_reply_.safety_stop;
    remote_events = remote_state_.events;
    SafetySupervisor::check_bias(safety_p_, safety_s_, ctrl_out_.force_base,
                                 contact_s_.in_contact);  // safety
    // A remote process's safety events (in process the supervisor is shared: drained below).
    if (!endpoint_ && link_reply_.safety_event_count != remote_safety_seen_) {
      remote_safety_seen_ = link_reply_.safety_event_count;
      const auto check = static_cast<SafetyCheck>(link_reply_.safety_check);
      events |= session_event_of(check);
      record_event(session_event_of(check), link_reply_.safety_value, link_reply_.safety_check);
    }
  }
  if (activations > 0) {
    events |= kEventSaturationOn;
    record_event(kEventSaturationOn, ctrl_out_.force_base.norm());
  }

  // 4. Safety: the protective stop latched by the supervisor (force limit, F/T faults). Its
  // event is logged by the drain below (in process) or came with the remote's packet (above).
  if (stop && outcome_ == Outcome::kRunning) {
    outcome_ = Outcome::kSafetyStop;
    events |= kEventSafetyStop;
  }
  const std::uint32_t fresh_events = remote_events & ~latched_remote_events_;
  for (std::uint32_t bit = 1; bit != 0 && bit <= fresh_events; bit <<= 1)
    if (fresh_events & bit) record_event(bit, remote_state_.normal_force);
  latched_remote_events_ |= remote_events;
  events |= remote_events;
  if ((remote_events & kEventChalkBroken) && outcome_ == Outcome::kRunning) {
    outcome_ = Outcome::kChalkBroken;
  }

  // The operator's view of the remote scene (a camera: the latest state that arrived).
  device_->observe({remote_state_.in_contact, remote_state_.tip_surface});

  // 6. Force feedback, then 7. write the device.
  FeedbackOutputs fout;
  if (mout.engaged && !stop && link_up_ && link_age_ <= link_sup_.stale_periods) {
    FeedbackInputs fin;
    fin.force_ee = ctrl_out_.force_ee;
    fin.q_e = remote_state_.ee.q;
    fin.p_h = p_h;
    fin.p_c = ctrl_out_.p_c;
    fin.error_rate_ee = ctrl_out_.error_rate_ee;
    fin.R_rb_to_hb = mapping_p_.R_hb_to_rb.transpose();
    fin.device_force_limit = device_->force_limit();
    fin.p_d = ctrl_out_.p_d;
    fin.saturated = ctrl_out_.saturated;
    feedback_->step(fin, fout);
    if (std::isfinite(fout.energy_tank_J)) {  // a feedback with an energy tank (scenario D)
      tank_J_ = fout.energy_tank_J;
      tank_min_J_ = std::isfinite(tank_min_J_) ? std::min(tank_min_J_, tank_J_) : tank_J_;
    }
    fout.force_device = TeleopModes::scale_force(teleop_p_, fout.force_device);
  }
  // Passivity sits between the feedback and the safety caps: the controller's damper is part of
  // the force the caps bound, and the observer books the force actually rendered.
  if (pass_p_.mode != Passivity::Mode::kOff) step_passivity(fresh, fout, out);
  fout.force_device = SafetySupervisor::limit_force(safety_p_, safety_s_, fout.force_device);
  last_rendered_ = fout.force_device;
  device_->write(fout.force_device);
  events |= drain_safety_events();  // safety: this tick's events to the audit log

  const ContactState cs =
      ContactClassifier::step(contact_p_, contact_s_, ctrl_out_.force_base, ctrl_out_.saturated);

  out.tick = k;
  out.t = clock_.time(k);
  out.stylus = v3(last_sample_.stylus.p);
  out.p_h = v3(p_h);
  out.p_d = v3(ctrl_out_.p_d);
  out.p_c = v3(ctrl_out_.p_c);
  out.p_ee = v3(remote_state_.ee.p);
  out.f_e = v3(ctrl_out_.force_base);
  out.f_ee = v3(ctrl_out_.force_ee);
  out.f_h = v3(fout.force_device);
  out.tip_surface = v3(remote_state_.tip_surface);
  out.normal_force = remote_state_.normal_force;
  out.joints = remote_state_.joint_positions;
  out.joint_count = static_cast<std::uint8_t>(remote_state_.joint_count);
  for (int j = 0; j < 3; ++j)
    out.sat[static_cast<size_t>(j)] = ctrl_out_.saturated[static_cast<size_t>(j)];
  out.contact_state = static_cast<std::uint8_t>(cs);
  out.engaged = mout.engaged;
  out.events = events;
  out.stylus_q = q4(last_sample_.stylus.q);
  out.q_ee = q4(remote_state_.ee.q);
  out.q_c = q4(ctrl_out_.q_c);
  out.m_ee = v3(remote_state_.sensor.torque);
  out.tank_J = std::isfinite(tank_J_) ? tank_J_ : 0.0;
  out.teleop_phase = static_cast<std::uint8_t>(teleop_s_.phase);
  out.align_error = teleop_s_.align_error;
  metrics_.add(out, activations);
  ++next_tick_;
}

// Master port of the passivity scheme: the remote's input energy (tdpa) raises the budget, the
// observer books the last tick, the controller damps the candidate force if needed.
void Session::step_passivity(bool fresh, FeedbackOutputs& fout, TickRecord& out) noexcept {
  if (fresh) {
    Passivity::receive(pass_p_, pass_s_, link_reply_.energy_in);
    remote_e_obs_ = link_reply_.energy_obs;
    remote_e_diss_ = link_reply_.energy_diss;
  }
  fout.force_device = Passivity::step_master(
      pass_p_, pass_s_, {last_sample_.stylus.p, last_rendered_, fout.force_device});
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

// Master-side link supervision: stale samples => zero force (the feedback is skipped); more
// than stop_misses => controlled stop (engaged forced off until the operator releases the
// clutch and the link is back, so re-engaging re-aligns both sides); long outage =>
// disconnected. Each event is logged once per outage.
void Session::supervise_link(bool fresh, std::uint32_t& events) noexcept {
  if (events & kEventLinkBadPacket) {
    if (!(link_flags_ & kEventLinkBadPacket)) record_event(kEventLinkBadPacket, 0.0);
    link_flags_ |= kEventLinkBadPacket;
  }
  const double age_s = clock_.time(link_age_ + 1);
  if (fresh) {
    if (link_flags_ & kEventLinkStale) {
      events |= kEventLinkRestored;
      record_event(kEventLinkRestored, clock_.time(link_age_));
    }
    link_age_ = 0;
    link_flags_ = 0;
    link_up_ = true;
    if (link_block_ && !last_sample_.engaged) link_block_ = false;
    return;
  }
  ++link_age_;
  if (!link_up_) return;  // nothing received yet (a delayed channel): nothing to supervise
  const auto raise = [&](std::uint32_t bit, bool cond) {
    if (!cond || (link_flags_ & bit)) return;
    link_flags_ |= bit;
    events |= bit;
    record_event(bit, age_s);
  };
  raise(kEventLinkStale, link_age_ > link_sup_.stale_periods);
  if (link_age_ > link_sup_.stop_misses) link_block_ = true;
  raise(kEventLinkStop, link_age_ > link_sup_.stop_misses);
  raise(kEventLinkDisconnected, link_age_ > link_sup_.disconnect_ticks);
}

}  // namespace teleop
