#include "teleop/core/safety_supervisor.h"

#include <cmath>
#include <cstring>

#include "teleop/core/param_fields.h"

namespace teleop {

const char* to_string(SafetyCheck c) noexcept {
  switch (c) {
    case SafetyCheck::kNone:
      return "none";
    case SafetyCheck::kForceLimit:
      return "force_limit";
    case SafetyCheck::kDeviceNonFinite:
      return "device_non_finite";
    case SafetyCheck::kDeviceStale:
      return "device_stale";
    case SafetyCheck::kDeviceRecovered:
      return "device_recovered";
    case SafetyCheck::kSensorNonFinite:
      return "ft_non_finite";
    case SafetyCheck::kSensorSaturated:
      return "ft_saturated";
    case SafetyCheck::kSensorFrozen:
      return "ft_frozen";
    case SafetyCheck::kSensorBiasDrift:
      return "ft_bias_drift";
    case SafetyCheck::kRemoteStale:
      return "remote_stale";
    case SafetyCheck::kCommandNonFinite:
      return "command_non_finite";
    case SafetyCheck::kWorkspace:
      return "workspace_clamp";
    case SafetyCheck::kReferenceRate:
      return "reference_rate_limit";
    case SafetyCheck::kCommandRate:
      return "command_rate_limit";
    case SafetyCheck::kForceCap:
      return "render_force_cap";
    case SafetyCheck::kForceRate:
      return "render_force_rate_limit";
    case SafetyCheck::kReset:
      return "safety_reset";
    case SafetyCheck::kDeviceError:
      return "device_error";
    case SafetyCheck::kCount:
      break;
  }
  return "?";
}

const char* safety_action(SafetyCheck c) noexcept {
  switch (c) {
    case SafetyCheck::kForceLimit:
    case SafetyCheck::kSensorNonFinite:
    case SafetyCheck::kSensorSaturated:
    case SafetyCheck::kSensorFrozen:
    case SafetyCheck::kSensorBiasDrift:
      return "protective hold, zero rendered force, run ended (latched until reset)";
    case SafetyCheck::kDeviceNonFinite:
      return "sample rejected, last sample held";
    case SafetyCheck::kDeviceStale:
      return "zero rendered force, reference held (latched until re-engaged)";
    case SafetyCheck::kDeviceRecovered:
      return "device fault cleared; re-engage to continue";
    case SafetyCheck::kRemoteStale:
      return "command re-based on the measured pose (no jump when the remote resumes)";
    case SafetyCheck::kCommandNonFinite:
      return "whole command rejected, last safe command held";
    case SafetyCheck::kWorkspace:
      return "commanded position clamped into the workspace box";
    case SafetyCheck::kReferenceRate:
      return "reference step rate-limited";
    case SafetyCheck::kCommandRate:
      return "command step rate-limited";
    case SafetyCheck::kForceCap:
      return "rendered force scaled down";
    case SafetyCheck::kForceRate:
      return "rendered force change rate-limited";
    case SafetyCheck::kReset:
      return "protective stop and device fault cleared";
    case SafetyCheck::kDeviceError:
      return "sample invalid, zero force; device fault after device_timeout periods";
    default:
      return "none";
  }
}

bool is_protective_stop(SafetyCheck c) noexcept {
  return c == SafetyCheck::kForceLimit || c == SafetyCheck::kSensorNonFinite ||
         c == SafetyCheck::kSensorSaturated || c == SafetyCheck::kSensorFrozen ||
         c == SafetyCheck::kSensorBiasDrift;
}

namespace {
using Params = SafetySupervisor::Params;

ParamFields<Params> fields() {
  return {
      field("force_limit", "N", &Params::force_limit, 0.1, 1e4,
            "protective stop when the sensed force magnitude exceeds this"),
      field("device_timeout", "periods", &Params::device_timeout, 1, 1000,
            "device fault when no fresh, finite sample arrived for this many periods"),
      field("remote_timeout", "periods", &Params::remote_timeout, 1, 1000,
            "remote stale when its pose did not change for this many periods although the "
            "command moved"),
      field("workspace_min", "m", &Params::workspace_min, -100.0, 100.0,
            "lower corner of the box the commanded position is clamped into (robot base)"),
      field("workspace_max", "m", &Params::workspace_max, -100.0, 100.0,
            "upper corner of the box the commanded position is clamped into (robot base)"),
      field("max_speed", "m/s", &Params::max_speed, 0.001, 100.0,
            "rate limit on reference and command position steps"),
      field("max_angular_speed", "rad/s", &Params::max_angular_speed, 0.001, 1000.0,
            "rate limit on reference and command orientation steps"),
      field("render_force_limit", "N", &Params::render_force_limit, 0.0, 1000.0,
            "cap on the rendered device force, independent of the feedback plugin"),
      field("render_force_rate", "N/s", &Params::render_force_rate, 1.0, 1e7,
            "cap on the change of the rendered device force"),
      field("ft_force_range", "N", &Params::ft_force_range, 0.1, 1e5,
            "F/T force range per axis: a reading at or beyond it is a saturated sensor"),
      field("ft_torque_range", "N m", &Params::ft_torque_range, 0.01, 1e4,
            "F/T torque range per axis: a reading at or beyond it is a saturated sensor"),
      field("ft_frozen_ticks", "ticks", &Params::ft_frozen_ticks, 0, 1000000,
            "a non-zero F/T reading bit-identical for this many ticks is frozen (0: off; set "
            "it for a sensor with noise)"),
      field("ft_bias_limit", "N", &Params::ft_bias_limit, 0.0, 1e3,
            "out-of-contact mean of the compensated force above this is bias drift (0: off)"),
      field("ft_bias_time_constant", "s", &Params::ft_bias_time_constant, 0.01, 1000.0,
            "time constant of the out-of-contact mean used by the bias-drift check"),
  };
}
}  // namespace

ParamTable SafetySupervisor::param_table() { return teleop::param_table(fields()); }

SafetySupervisor::Params SafetySupervisor::configure(const ParamValues& values, int rate_hz) {
  Params p = stored_params(fields(), values);
  for (int i = 0; i < 3; ++i) {
    if (!(p.workspace_min[i] < p.workspace_max[i]))
      throw ConfigError("safety.workspace_min: must be below safety.workspace_max on every axis");
  }
  p.dt = 1.0 / rate_hz;
  p.ft_bias_alpha = 1.0 - std::exp(-p.dt / p.ft_bias_time_constant);
  return p;
}

SafetySupervisor::State SafetySupervisor::make_state(const Pose& robot_start) noexcept {
  State s;
  s.last_good.stylus = Pose{};
  s.last_ref = robot_start;
  s.last_cmd = robot_start;
  s.last_measured = robot_start;
  return s;
}

namespace {

constexpr std::uint32_t bit(SafetyCheck c) noexcept { return 1u << static_cast<unsigned>(c); }

// Raises `c` this tick; an event is recorded only on its onset (not active last tick), so a
// limit that acts for a second writes one line, not a thousand.
void raise(SafetySupervisor::State& s, SafetyCheck c, double value) noexcept {
  const bool onset = (s.was_active & bit(c)) == 0;
  s.active |= bit(c);
  if (!onset || s.event_count >= SafetySupervisor::State::kMaxEvents) return;
  s.events[static_cast<size_t>(s.event_count++)] = {c, value};
}

void latch_stop(SafetySupervisor::State& s, SafetyCheck c, double value) noexcept {
  if (!s.stopped) s.stop_cause = c;
  s.stopped = true;
  raise(s, c, value);
}

// Exact equality of the values (not memcmp: Pose has padding before the aligned quaternion).
bool equal(const Pose& a, const Pose& b) noexcept {
  return a.p == b.p && a.q.coeffs() == b.q.coeffs();
}

bool finite(const Pose& p) noexcept { return p.p.allFinite() && p.q.coeffs().allFinite(); }
bool finite(const Wrench& w) noexcept { return w.force.allFinite() && w.torque.allFinite(); }

// Moves `next` towards `prev` so that the step is at most `max_step` (position) and
// `max_angle` (orientation). Returns true when it limited.
bool limit_step(const Pose& prev, double max_step, double max_angle, Vec3& p, Quat& q) noexcept {
  bool limited = false;
  const Vec3 d = p - prev.p;
  const double n = d.norm();
  if (n > max_step) {
    p = prev.p + d * (max_step / n);
    limited = true;
  }
  const double angle = prev.q.angularDistance(q);
  if (angle > max_angle) {
    q = prev.q.slerp(max_angle / angle, q).normalized();
    limited = true;
  }
  return limited;
}

}  // namespace

void SafetySupervisor::begin_tick(State& s) noexcept {
  s.was_active = s.active;
  s.active = 0;
  s.event_count = 0;
  // Latched faults stay active, so they report once.
  if (s.stopped) s.active |= bit(s.stop_cause);
  if (s.device_fault) s.active |= bit(SafetyCheck::kDeviceStale);
}

DeviceSample SafetySupervisor::check_device(const Params& p, State& s, const DeviceSample& in,
                                            bool& fresh) noexcept {
  const bool is_finite = finite(in.stylus);
  fresh = in.valid && is_finite;
  if (in.valid && !is_finite) raise(s, SafetyCheck::kDeviceNonFinite, 0.0);
  if (fresh) {
    s.last_good = in;
    s.stale = 0;
    s.armed = true;
    if (s.device_fault && !in.engaged) {
      s.device_fault = false;
      s.active &= ~bit(SafetyCheck::kDeviceStale);
      raise(s, SafetyCheck::kDeviceRecovered, 0.0);
    }
  } else if (s.armed && ++s.stale >= p.device_timeout && !s.device_fault) {
    s.device_fault = true;
    raise(s, SafetyCheck::kDeviceStale, static_cast<double>(s.stale));
  }
  DeviceSample out = s.last_good;
  out.valid = fresh;
  if (s.device_fault) out.engaged = false;
  return out;
}

void SafetySupervisor::reset_reference(State& s, const Pose& current) noexcept {
  s.last_ref = current;
  s.last_cmd = current;
}

void SafetySupervisor::limit_reference(const Params& p, State& s, Vec3& p_ref,
                                       Quat& q_ref) noexcept {
  if (!p_ref.allFinite() || !q_ref.coeffs().allFinite()) {
    p_ref = s.last_ref.p;
    q_ref = s.last_ref.q;
    return;
  }
  const Vec3 asked = p_ref;
  if (limit_step(s.last_ref, p.max_speed * p.dt, p.max_angular_speed * p.dt, p_ref, q_ref))
    raise(s, SafetyCheck::kReferenceRate, (asked - s.last_ref.p).norm());
  s.last_ref = {p_ref, q_ref};
}

Wrench SafetySupervisor::check_sensor(const Params& p, State& s, const Wrench& raw) noexcept {
  if (!finite(raw)) {
    latch_stop(s, SafetyCheck::kSensorNonFinite, 0.0);
    return s.last_sensor;
  }
  const double f_axis = raw.force.cwiseAbs().maxCoeff();
  const double m_axis = raw.torque.cwiseAbs().maxCoeff();
  if (f_axis >= p.ft_force_range || m_axis >= p.ft_torque_range)
    latch_stop(s, SafetyCheck::kSensorSaturated, f_axis);
  // Frozen: the same bits again and again. A real sensor's noise changes the last bits every
  // sample; a noiseless simulated sensor repeats legitimately (hence off by default), and an
  // exact zero (such a sensor out of contact) never counts.
  static_assert(sizeof(Wrench) == 6 * sizeof(double), "Wrench must have no padding for memcmp");
  const bool same = std::memcmp(&raw, &s.last_sensor, sizeof(Wrench)) == 0;
  const bool zero = raw.force.isZero(0.0) && raw.torque.isZero(0.0);
  s.frozen = same && !zero ? s.frozen + 1 : 0;
  if (p.ft_frozen_ticks > 0 && s.frozen >= p.ft_frozen_ticks)
    latch_stop(s, SafetyCheck::kSensorFrozen, static_cast<double>(s.frozen));
  const double sensed = raw.force.norm();
  if (!(sensed <= p.force_limit)) latch_stop(s, SafetyCheck::kForceLimit, sensed);
  s.last_sensor = raw;
  return raw;
}

void SafetySupervisor::check_bias(const Params& p, State& s, const Vec3& force,
                                  bool in_contact) noexcept {
  if (p.ft_bias_limit <= 0.0 || in_contact || !force.allFinite()) return;
  s.bias_mean += p.ft_bias_alpha * (force - s.bias_mean);
  const double m = s.bias_mean.norm();
  if (m > p.ft_bias_limit) latch_stop(s, SafetyCheck::kSensorBiasDrift, m);
}

Pose SafetySupervisor::check_command(const Params& p, State& s, const Vec3& p_c, const Quat& q_c,
                                     const Pose& measured) noexcept {
  // Remote watchdog: the measured pose repeats bit for bit although the last command asked for
  // another one (or it was already stale).
  const bool same = equal(measured, s.last_measured);
  const bool moved = !equal(s.last_cmd, measured);
  s.remote_stale = same && (moved || s.remote_stale > 0) ? s.remote_stale + 1 : 0;
  s.last_measured = measured;
  if (s.remote_stale >= p.remote_timeout && finite(measured)) {
    raise(s, SafetyCheck::kRemoteStale, static_cast<double>(s.remote_stale));
    s.last_cmd = measured;
  }
  Pose cmd{p_c, q_c};
  if (!finite(cmd)) {
    raise(s, SafetyCheck::kCommandNonFinite, 0.0);
    return s.last_cmd;
  }
  const Vec3 clamped = cmd.p.cwiseMax(p.workspace_min).cwiseMin(p.workspace_max);
  if (clamped != cmd.p) {
    raise(s, SafetyCheck::kWorkspace, (clamped - cmd.p).norm());
    cmd.p = clamped;
  }
  const Vec3 asked = cmd.p;
  if (limit_step(s.last_cmd, p.max_speed * p.dt, p.max_angular_speed * p.dt, cmd.p, cmd.q))
    raise(s, SafetyCheck::kCommandRate, (asked - s.last_cmd.p).norm());
  s.last_cmd = cmd;
  return cmd;
}

Vec3 SafetySupervisor::limit_force(const Params& p, State& s, const Vec3& f) noexcept {
  Vec3 out = f;
  if (s.stopped || s.device_fault || !f.allFinite()) out.setZero();
  // A relative tolerance of 1e-12: a feedback plugin that already clamped to the device limit
  // may land an ulp above it, which is no reason to rescale (and log) the force.
  const double n = out.norm();
  if (n > p.render_force_limit * (1.0 + 1e-12)) {
    raise(s, SafetyCheck::kForceCap, n);
    out *= p.render_force_limit / n;
  }
  // The rate cap also applies on the way down, except to a fault's zero: a fault removes the
  // force at once (a stale device may not be able to render a ramp anyway).
  const bool faulted = s.stopped || s.device_fault;
  const Vec3 d = out - s.last_force;
  const double dn = d.norm();
  const double max_step = p.render_force_rate * p.dt;
  if (!faulted && dn > max_step) {
    raise(s, SafetyCheck::kForceRate, dn / p.dt);
    out = s.last_force + d * (max_step / dn);
  }
  s.last_force = out;
  return out;
}

void SafetySupervisor::reset(State& s) noexcept {
  const bool any = s.stopped || s.device_fault;
  s.stopped = false;
  s.stop_cause = SafetyCheck::kNone;
  s.device_fault = false;
  s.stale = 0;
  s.frozen = 0;
  s.bias_mean.setZero();
  s.active = 0;
  if (any) raise(s, SafetyCheck::kReset, 0.0);
}

}  // namespace teleop
