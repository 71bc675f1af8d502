// Time-domain passivity: observer and controller for the master and remote ports.
#include "teleop/core/passivity.h"

#include <algorithm>
#include <cmath>

#include "teleop/core/enum_names.h"

namespace teleop {

namespace {
constexpr EnumName<Passivity::Mode> kModes[] = {
    {Passivity::Mode::kOff, "off"},
    {Passivity::Mode::kPoPc, "po_pc"},
    {Passivity::Mode::kTdpa, "tdpa"},
};
}  // namespace

ParamTable Passivity::param_table() {
  return {
      string_param(
          "mode", "off", {"off", "po_pc", "tdpa"},
          "off; po_pc: Ryu-Hannaford passivity observer/controller on the master port; "
          "tdpa: energy-exchange TDPA on both ports, input energies sent with the packets"),
      scalar_param("max_damping", "N s/m", 50.0, 0.0, 1e5,
                   "cap of the master passivity controller's damping alpha; above about m/dt "
                   "(stylus apparent mass m) the sampled damper itself chatters"),
      scalar_param("max_force", "N", 10.0, 0.0, 1e3,
                   "cap of the master passivity controller's damping force |alpha v|"),
      scalar_param("min_velocity", "m/s", 1e-4, 1e-9, 1.0,
                   "no damping below this stylus speed (alpha grows as 1/|v|^2)"),
      scalar_param("velocity_filter", "s", 0.01, 0.0, 1.0,
                   "time constant of the low-passed stylus velocity the master controller damps "
                   "(0: raw difference; a device's encoder counts make that 0 on most ticks)"),
      scalar_param("drift_speed", "m/s", 0.02, 0.0, 10.0,
                   "tdpa: speed at which a remote reference held back by the energy limit "
                   "catches up with the master's, on top of the master's own motion"),
      scalar_param("power_scale", "", 1.0, 1e-6, 1e6,
                   "tdpa: remote energy per unit of master energy (kappa; the force scale of the "
                   "coupling, e.g. K_P / K_h): E_out,M <= E_in,S / kappa, E_out,S <= kappa E_in,M"),
  };
}

Passivity::Params Passivity::configure(const ParamValues& values, int rate_hz, Side side) {
  if (rate_hz <= 0) throw ConfigError("passivity: rate_hz must be positive");
  Params p;
  p.side = side;
  p.dt = 1.0 / rate_hz;
  if (!values.contains("mode")) return p;  // a scenario built in code without the section: off
  const std::string& mode = values.text("mode");
  const auto m = value_of(kModes, mode);
  if (!m) throw ConfigError("passivity.mode: '" + mode + "' is not one of off, po_pc, tdpa");
  p.mode = *m;
  p.side = side;
  p.dt = 1.0 / rate_hz;
  p.max_damping = values.scalar("max_damping");
  p.max_force = values.scalar("max_force");
  p.min_velocity = values.scalar("min_velocity");
  p.velocity_gain = p.dt / (values.scalar("velocity_filter") + p.dt);
  p.max_catch_up = values.scalar("drift_speed") * p.dt;
  const double kappa = values.scalar("power_scale");
  p.receive_scale = side == Side::kMaster ? 1.0 / kappa : kappa;
  return p;
}

const char* Passivity::to_string(Mode m) noexcept { return name_of(kModes, m); }

void Passivity::receive(const Params& p, State& s, double energy_in) noexcept {
  if (p.mode != Mode::kTdpa || !std::isfinite(energy_in)) return;
  s.budget = std::max(s.budget, p.receive_scale * energy_in);
}

namespace {
// Splits the energy `de` (> 0: into the network) into the port's in/out books.
void book(Passivity::State& s, double de) noexcept {
  if (de > 0.0) {
    s.e_in += de;
  } else {
    s.e_out -= de;
  }
}
}  // namespace

Vec3 Passivity::step_master(const Params& p, State& s, const MasterInputs& in) noexcept {
  if (p.mode == Mode::kOff) return in.f_candidate;
  if (!s.started) {
    s.x_prev = in.x;
    s.started = true;
  }
  const Vec3 dx = in.x - s.x_prev;
  s.x_prev = in.x;
  // Observer: the force the device held over the last tick times the displacement it produced.
  const double de = -in.f_rendered_prev.dot(dx);
  if (std::isfinite(de)) book(s, de);
  if (p.mode == Mode::kPoPc) s.budget = s.e_in;

  // Controller: if the candidate force would deliver more than what is left, add the damper.
  s.alpha = 0.0;
  s.v_filt += p.velocity_gain * (dx / p.dt - s.v_filt);
  const Vec3& v = s.v_filt;
  const double speed = v.norm();
  const double out_next = in.f_candidate.dot(v) * p.dt;  // energy out if the motion continues
  // po_pc: a deficit left by the last tick (the motion differed from the prediction) is
  // dissipated now, as in Ryu-Hannaford. tdpa: only the other side's input refills it, so the
  // controller just stops the output (damping harder makes the damper itself chatter).
  const double avail = p.mode == Mode::kPoPc ? observed(s) : std::max(observed(s), 0.0);
  if (!(speed > p.min_velocity) || !(out_next > avail)) return in.f_candidate;
  double alpha = (out_next - avail) / (speed * speed * p.dt);
  alpha = std::min({alpha, p.max_damping, p.max_force / speed});
  if (!std::isfinite(alpha) || alpha <= 0.0) return in.f_candidate;
  s.alpha = alpha;
  s.e_diss += alpha * speed * speed * p.dt;
  return in.f_candidate - alpha * v;
}

Vec3 Passivity::step_remote(const Params& p, State& s, const Vec3& p_ref,
                            const Vec3& f_exerted) noexcept {
  if (p.mode != Mode::kTdpa) return p_ref;
  if (!p_ref.allFinite() || !f_exerted.allFinite()) return s.started ? s.x_prev : p_ref;
  if (!s.started) {
    realign(s, p_ref);
    s.f_prev = f_exerted;
    return p_ref;
  }
  // Observer: energy the last reference step delivered to the plant (trapezoid in the force,
  // exact for a spring-like plant); > 0 leaves the network.
  book(s, -0.5 * (s.f_prev + f_exerted).dot(s.dp_prev));

  // The step toward the master's reference: its own motion, plus at most max_catch_up of the
  // lag the energy limit left (drift compensation without jumps).
  const Vec3 lag = p_ref - s.x_prev;
  const Vec3 master_step = p_ref - s.ref_prev;
  s.ref_prev = p_ref;
  Vec3 step = lag;
  const double excess = (lag - master_step).norm();
  if (excess > p.max_catch_up) step = master_step + (lag - master_step) * (p.max_catch_up / excess);
  // Controller: limit the next step to the energy that is left.
  const double out_next = f_exerted.dot(step);
  const double avail = std::max(observed(s), 0.0);
  double scale = 1.0;
  if (out_next > avail) scale = avail / out_next;  // out_next > avail >= 0
  s.alpha = 1.0 - scale;
  s.e_diss += (1.0 - scale) * std::max(out_next, 0.0);
  s.dp_prev = scale * step;
  s.x_prev += s.dp_prev;
  s.f_prev = f_exerted;
  return s.x_prev;
}

void Passivity::realign(State& s, const Vec3& p) noexcept {
  s.x_prev = p;
  s.ref_prev = p;
  s.dp_prev.setZero();
  s.started = true;
}

}  // namespace teleop
