#include "teleop/engine/session.h"

#include <utility>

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

FaultPlan fault_plan(const Scenario& sc) { return FaultPlan::configure(sc.faults, sc.rate_hz); }

// The master <-> remote link of `sc`, from the registry's transport entry: `local` (the link owns
// the remote endpoint) or a transport plugin such as dds (the endpoint runs in teleop-remote).
std::unique_ptr<RemoteLink> make_link(const Scenario& sc, const BlockRegistry& registry,
                                      const std::string& resource_dir) {
  const std::string& transport = sc.transport.text("plugin");
  if (const BlockRegistry::Entry* e = registry.find(BlockKind::kTransport, transport))
    return std::get<TransportFactoryFn>(e->factory)(sc, {&registry, resource_dir});
  throw ScenarioError(sc.source_file, 0, 0, "transport.plugin",
                      "transport '" + transport + "' is not available in this program");
}

MetricsConfig metrics_config(const Scenario& sc) {
  MetricsConfig mc;
  mc.human_mean_N = sc.metrics.scalar("human_mean_N");
  mc.human_peak_N = sc.metrics.scalar("human_peak_N");
  mc.axis = sc.metrics.text("axis")[0] - 'x';
  return mc;
}

}  // namespace

Session::Session(const Scenario& scenario, const BlockRegistry& registry,
                 const std::string& resource_dir)
    : scenario_(scenario),
      clock_{scenario.rate_hz},
      faults_(fault_plan(scenario)),
      master_(scenario, registry, resource_dir, faults_, log_),
      link_(make_link(scenario, registry, resource_dir)),
      supervisor_(SupervisionParams::from(scenario.transport, scenario.rate_hz), clock_),
      metrics_(metrics_config(scenario)) {
  intended_ = master_.device().intended_strokes();
  traits_ = master_.device().traits();
  RemoteState initial;
  link_->initial_state(initial);
  master_.start(initial);
  total_ticks_ = clock_.ticks(scenario.duration);
}

Session::~Session() = default;

Outcome Session::outcome() const noexcept {
  if (outcome_ != Outcome::kRunning) return outcome_;
  return next_tick_ >= total_ticks_ ? Outcome::kSuccess : Outcome::kRunning;
}

std::uint32_t Session::record_fault_events(std::int64_t k) noexcept {
  std::uint32_t bits = 0;
  for (int i = 0; i < static_cast<int>(FaultKind::kCount); ++i) {
    const auto f = static_cast<FaultKind>(i);
    if (faults_.end(f) <= faults_.begin(f)) continue;
    const auto d = static_cast<std::uint8_t>(i);
    const double seconds = clock_.time(faults_.end(f) - faults_.begin(f));
    if (k == faults_.begin(f)) {
      log_.record(kEventFaultStart, seconds, d);
      bits |= kEventFaultStart;
    }
    if (k == faults_.end(f)) {
      log_.record(kEventFaultEnd, seconds, d);
      bits |= kEventFaultEnd;
    }
  }
  return bits;
}

void Session::reset_safety() noexcept {
  log_.set_tick(next_tick_);
  master_.reset_safety();  // the remote half and its controller follow on the next command
  if (outcome_ == Outcome::kSafetyStop) outcome_ = Outcome::kRunning;
}

void Session::set_teleop(const TeleopModes::Params& p) noexcept {
  log_.set_tick(next_tick_);
  master_.set_teleop(p);
}

bool Session::apply_retune(Retune& r) noexcept {
  if (!r.live || r.applied || r.scenario.controller.plugin != scenario_.controller.plugin ||
      r.scenario.feedback.plugin != scenario_.feedback.plugin)
    return false;
  RemoteEndpoint* remote = r.controller ? link_->in_process_endpoint() : nullptr;
  if (r.controller && (remote == nullptr || !r.controller->take_state(remote->controller())))
    return false;
  if (r.feedback && !r.feedback->take_state(master_.feedback())) return false;
  if (remote != nullptr) remote->swap_controller(r.controller);
  if (r.feedback) master_.swap_feedback(r.feedback);
  std::swap(scenario_, r.scenario);
  log_.set_tick(next_tick_);
  log_.record(kEventParamsRetuned, static_cast<double>(r.changed.size()), 0,
              log_.add_text(r.summary.c_str()));
  master_.raise_events(kEventParamsRetuned);
  r.applied = true;
  return true;
}

Retune Session::retune(const Scenario& edited, const BlockRegistry& registry,
                       const std::string& resource_dir) {
  Retune r = prepare_retune(scenario_, edited, registry, resource_dir);
  if (r.live) apply_retune(r);
  return r;
}

void Session::initial_record(TickRecord& out) const noexcept {
  const RemoteState& r = master_.remote();
  out = TickRecord{};
  out.t = clock_.time(next_tick_);
  out.tick = next_tick_;
  out.p_ee = out.p_h = out.p_d = out.p_c = {r.ee.p.x(), r.ee.p.y(), r.ee.p.z()};
  out.q_ee = out.q_c = {r.ee.q.x(), r.ee.q.y(), r.ee.q.z(), r.ee.q.w()};
  const Vec3& stylus = master_.sample().stylus.p;
  out.stylus = {stylus.x(), stylus.y(), stylus.z()};
  out.tip_surface = {r.tip_surface.x(), r.tip_surface.y(), r.tip_surface.z()};
  out.joints = r.joint_positions;
  out.joint_count = static_cast<std::uint8_t>(r.joint_count);
}

void Session::tick(TickRecord& out) noexcept {
  if (finished()) return;
  const std::int64_t k = next_tick_;
  log_.set_tick(k);
  std::uint32_t events = faults_.any() ? record_fault_events(k) : 0u;

  // Master: device -> modes -> mapping -> filters -> reference limit -> command.
  master_.command(k, supervisor_.blocked(), events, cmd_);
  // Link: the remote tick runs behind it (in process) or in teleop-remote (dds).
  bool fresh = link_->exchange(k, cmd_, reply_);
  const bool bad = fresh && !plausible(reply_);
  if (bad) fresh = false;
  supervisor_.update(fresh, bad, master_.sample().engaged, log_, events);

  bool stop = false;
  std::uint32_t remote_events = 0;
  int activations = 0;
  if (bad) master_.receive_safety(reply_);  // the state is dropped, a remote stop is not
  if (fresh) {
    master_.receive(reply_);
    stop = reply_.safety_stop;
    remote_events = reply_.state.events;
    activations = reply_.ctrl.activations;
  }
  if (activations > 0) {
    events |= kEventSaturationOn;
    log_.record(kEventSaturationOn, master_.ctrl().force_base.norm());
  }
  // The protective stop latched by either safety half; its event is logged with the master's
  // safety events (render()).
  if (stop && outcome_ == Outcome::kRunning) {
    outcome_ = Outcome::kSafetyStop;
    events |= kEventSafetyStop;
  }
  const std::uint32_t fresh_events = remote_events & ~latched_remote_events_;
  for (std::uint32_t bit = 1; bit != 0 && bit <= fresh_events; bit <<= 1)
    if (fresh_events & bit) log_.record(bit, master_.remote().normal_force);
  latched_remote_events_ |= remote_events;
  events |= remote_events;
  if ((remote_events & kEventChalkBroken) && outcome_ == Outcome::kRunning) {
    outcome_ = Outcome::kChalkBroken;
  }

  // Master: feedback -> passivity -> force caps -> device, contact, the record.
  master_.render(fresh, supervisor_.feedback_ok() && !stop, reply_, events, out);
  out.tick = k;
  out.t = clock_.time(k);
  out.events = events;
  metrics_.add(out, activations);
  ++next_tick_;
}

}  // namespace teleop
