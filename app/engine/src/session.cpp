#include "teleop/engine/session.h"

#include <cmath>

#include "teleop/engine/local_link.h"

namespace teleop {

const char* to_string(Outcome o) noexcept {
  switch (o) {
    case Outcome::kRunning: return "running";
    case Outcome::kSuccess: return "success";
    case Outcome::kSafetyStop: return "safety_stop";
    case Outcome::kChalkBroken: return "chalk_broken";
    case Outcome::kInterrupted: return "interrupted";
  }
  return "?";
}

namespace {

template <typename Fn>
auto create(const Scenario& sc, const BlockRegistry& reg, BlockKind kind, const PluginSection& sec,
            const BlockContext& ctx) {
  const BlockRegistry::Entry* e = reg.find(kind, sec.plugin);
  const std::string section = to_string(kind);
  if (!e) {
    throw ScenarioError(sc.source_file, 0, 0, section + ".plugin",
                        "plugin '" + sec.plugin + "' is not available");
  }
  try {
    auto block = std::get<Fn>(e->factory)(sec.values, ctx);
    if (!block) throw ConfigError("the plugin returned no block");
    return block;
  } catch (const ConfigError& ex) {
    throw ScenarioError(sc.source_file, 0, 0, section,
                        "plugin '" + sec.plugin + "' rejected its parameters: " + ex.what());
  }
}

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
  device_ = create<DeviceFactoryFn>(scenario, registry, BlockKind::kDevice, scenario.device, ctx);
  controller_ = create<ControllerFactoryFn>(scenario, registry, BlockKind::kController,
                                            scenario.controller, ctx);
  feedback_ =
      create<FeedbackFactoryFn>(scenario, registry, BlockKind::kFeedback, scenario.feedback, ctx);
  remote_ = create<RemoteFactoryFn>(scenario, registry, BlockKind::kRemote, scenario.remote, ctx);
  intended_ = device_->intended_strokes();

  mapping_p_ = StylusMapping::configure(scenario.mapping);
  filter_p_ = TremorFilter::configure(scenario.filter);
  pos_filter_s_ = TremorFilter::make_state(filter_p_);
  rot_filter_s_ = OrientationFilter::make_state(filter_p_);
  contact_p_ = ContactClassifier::configure(scenario.contact, scenario.rate_hz);
  force_limit_ = scenario.safety.scalar("force_limit");
  MetricsConfig mc;
  mc.human_mean_N = scenario.metrics.scalar("human_mean_N");
  mc.human_peak_N = scenario.metrics.scalar("human_peak_N");
  mc.axis = scenario.metrics.text("axis")[0] - 'x';
  metrics_ = MetricsAccumulator(mc);

  // The master <-> remote link: in-process by default, or a registered transport (dds).
  link_sup_ = SupervisionParams::from(scenario.transport, scenario.rate_hz);
  const std::string& transport = scenario.transport.text("plugin");
  if (transport == "local") {
    endpoint_ = std::make_unique<RemoteEndpoint>(*controller_, *remote_, force_limit_, link_sup_);
    link_ = std::make_unique<LocalLink>(
        *endpoint_, channel_params(scenario.transport, scenario.rate_hz, true),
        channel_params(scenario.transport, scenario.rate_hz, false), scenario.seed);
  } else if (const LinkFactoryFn* make = find_link_factory(transport)) {
    link_ = (*make)(scenario);
  } else {
    throw ScenarioError(scenario.source_file, 0, 0, "transport.plugin",
                        "transport '" + transport + "' is not available in this program");
  }
  link_->initial_state(remote_state_);
  mapping_s_ = StylusMapping::make_state(remote_state_.ee);
  controller_->reset(remote_state_.ee);
  ctrl_out_.p_d = ctrl_out_.p_c = remote_state_.ee.p;
  ctrl_out_.q_c = remote_state_.ee.q;
  total_ticks_ = clock_.ticks(scenario.duration);
}

Session::~Session() = default;

Outcome Session::outcome() const noexcept {
  if (outcome_ != Outcome::kRunning) return outcome_;
  return next_tick_ >= total_ticks_ ? Outcome::kSuccess : Outcome::kRunning;
}

void Session::record_event(std::uint32_t kind, double value) noexcept {
  if (event_count_ >= kMaxEvents) {
    ++events_dropped_;
    return;
  }
  events_[static_cast<size_t>(event_count_++)] = {next_tick_, kind, value};
}

void Session::tick(TickRecord& out) noexcept {
  if (finished()) return;
  const std::int64_t k = next_tick_;
  std::uint32_t events = 0;

  // 1. Read the device. An invalid sample is replaced by the last valid one.
  DeviceSample sample;
  device_->read(k, sample);
  const bool finite = sample.stylus.p.allFinite() && sample.stylus.q.coeffs().allFinite();
  if (sample.valid && finite) {
    last_sample_ = sample;
  } else {
    events |= kEventInvalidSample;
  }

  // 2. Haptic controller: 1:1 mapping and tremor filters.
  StylusMapping::Inputs min{last_sample_.stylus, last_sample_.engaged && !link_block_,
                            remote_state_.ee};
  StylusMapping::Outputs mout;
  StylusMapping::step(mapping_p_, mapping_s_, min, mout);
  if (mout.just_engaged) {
    TremorFilter::reset(pos_filter_s_);
    OrientationFilter::reset(rot_filter_s_);
    ++engage_epoch_;  // the remote re-aligns its controller on the new epoch
    feedback_->reset();
    events |= kEventEngaged;
    record_event(kEventEngaged, 0.0);
  }
  // While disengaged the mapping holds its last target, so the robot stays under admittance
  // control around a fixed reference (compliant hold) and the force is still measured.
  const Vec3 p_h = TremorFilter::step(filter_p_, pos_filter_s_, mout.target.p);
  const Quat q_h = OrientationFilter::step(filter_p_, rot_filter_s_, mout.target.q);
  // 3.-5. Remote side, through the link (remote_endpoint.cpp): interaction controller on the
  // sensor reading taken at the start of the tick, safety force check, remote robot step.
  link_cmd_.seq = static_cast<std::uint64_t>(k) + 1;
  link_cmd_.send_tick = k;
  link_cmd_.p_h = p_h;
  link_cmd_.q_h = q_h;
  link_cmd_.engaged = mout.engaged;
  link_cmd_.engage_epoch = engage_epoch_;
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
  }
  if (activations > 0) {
    events |= kEventSaturationOn;
    record_event(kEventSaturationOn, ctrl_out_.force_base.norm());
  }
  if (stop) {
    outcome_ = Outcome::kSafetyStop;
    events |= kEventSafetyStop;
    record_event(kEventSafetyStop, link_reply_.sensed_force);
  }
  const std::uint32_t fresh_events = remote_events & ~latched_remote_events_;
  for (std::uint32_t bit = 1; bit != 0 && bit <= fresh_events; bit <<= 1)
    if (fresh_events & bit) record_event(bit, remote_state_.normal_force);
  latched_remote_events_ |= remote_events;
  events |= remote_events;
  if ((remote_events & kEventChalkBroken) && outcome_ == Outcome::kRunning) {
    outcome_ = Outcome::kChalkBroken;
  }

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
    feedback_->step(fin, fout);
    if (!fout.force_device.allFinite()) fout.force_device.setZero();
  }
  device_->write(fout.force_device);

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
  for (int j = 0; j < 3; ++j) out.sat[static_cast<size_t>(j)] = ctrl_out_.saturated[static_cast<size_t>(j)];
  out.contact_state = static_cast<std::uint8_t>(cs);
  out.engaged = mout.engaged;
  out.events = events;
  out.stylus_q = q4(last_sample_.stylus.q);
  out.q_ee = q4(remote_state_.ee.q);
  out.q_c = q4(ctrl_out_.q_c);
  out.m_ee = v3(remote_state_.sensor.torque);
  metrics_.add(out, activations);
  ++next_tick_;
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
