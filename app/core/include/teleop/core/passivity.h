#pragma once
/// \file Time-domain passivity on the teleoperation loop (docs/network.md#time-domain-passivity):
/// - `po_pc`: Ryu & Hannaford's passivity observer (PO) on the master (haptic device) port and
///   its passivity controller (PC), a variable damper in parallel with the rendered force;
/// - `tdpa`: Artigas et al.'s energy-exchange time-domain passivity approach for delayed
///   channels: each port books the energy entering (`in`) and leaving (`out`) the network, the
///   cumulative input energy travels with the packets, and each side's PC keeps its output below
///   the input energy it received from the other side: E_out,M <= E_in,S / kappa and
///   E_out,S <= kappa E_in,M (kappa = `power_scale`). Cumulative energies make it robust to loss:
///   a lost packet only delays the budget update, it never adds energy.
///
/// Ports and signs (energy > 0 flows *into* the network made of couplings, channel, controller):
/// - master port: force f rendered on the stylus, stylus position x (both device frame H_b);
///   energy into the network over a tick = -f(k-1) . (x(k) - x(k-1)) (exact for the device's
///   zero-order-held force). Pressing into a rendered wall: f opposes the motion, energy > 0.
/// - remote port: reference position p fed to the interaction controller and the force f_x the
///   tool exerts on the environment (both R_b); energy leaving the network into the remote plant
///   over a tick = f_x . (p(k) - p(k-1)) (trapezoidal in f_x). The admittance controller on a
///   passive environment is passive from this port (docs/network.md).
///
/// House style: immutable Params, caller-owned State, static noexcept steps that never allocate,
/// lock, log or throw. Qt-free.
#include <cstdint>

#include "teleop/core/param.h"
#include "teleop/core/types.h"

namespace teleop {

/// The time-domain passivity block (one instance per port: master and remote).
class Passivity {
 public:
  /// Which scheme runs (`passivity.mode`).
  enum class Mode : std::uint8_t { kOff, kPoPc, kTdpa };
  /// Which port this instance observes.
  enum class Side : std::uint8_t { kMaster, kRemote };

  /// Validated parameters.
  struct Params {
    Mode mode = Mode::kOff;
    Side side = Side::kMaster;
    double dt = 1e-3;            ///< s, one tick
    double max_damping = 50.0;   ///< N s/m, cap of the master PC's damping alpha
    double max_force = 10.0;     ///< N, cap of the master PC's damping force |alpha v|
    double min_velocity = 1e-4;  ///< m/s, no damping below this stylus speed (alpha ~ 1/|v|^2)
    /// Low-pass gain of the stylus velocity the PC uses, dt / (tau + dt): an encoder's counts
    /// make the raw difference 0 on most ticks (the observer always books the exact energy).
    double velocity_gain = 1.0;
    /// Received energies are multiplied by this before they become the budget: 1/kappa on the
    /// master, kappa on the remote (kappa = power_scale, remote energy per master energy).
    double receive_scale = 1.0;
    /// Remote: a reference that lagged behind the master's catches up by at most this much per
    /// tick beyond the master's own step (m; `drift_speed` * dt), so it never jumps.
    double max_catch_up = 2e-5;
  };

  /// Energy books of one port (J, in the port's own units).
  struct State {
    double e_in = 0.0;    ///< cumulative energy that entered the network at this port
    double e_out = 0.0;   ///< cumulative energy that left the network at this port
    double e_diss = 0.0;  ///< cumulative energy dissipated by this port's PC
    double budget = 0.0;  ///< energy this port may output: own e_in (po_pc) or received (tdpa)
    double alpha = 0.0;   ///< master: PC damping of the last step (N s/m); remote: 1 - step scale
    Vec3 x_prev = Vec3::Zero();    ///< master: stylus; remote: reference fed to the controller
    Vec3 v_filt = Vec3::Zero();    ///< master: low-passed stylus velocity (m/s)
    Vec3 f_prev = Vec3::Zero();    ///< remote: exerted force at the start of the last step
    Vec3 dp_prev = Vec3::Zero();   ///< remote: the last reference step
    Vec3 ref_prev = Vec3::Zero();  ///< remote: the master's reference at the last step
    bool started = false;          ///< x_prev is valid
  };

  /// Master step: `x` the stylus position now, `f_rendered_prev` the force the device actually
  /// rendered over the last tick (after every cap), `f_candidate` the feedback's force for the
  /// next tick. Writes the force to render (before the safety caps).
  struct MasterInputs {
    Vec3 x = Vec3::Zero();
    Vec3 f_rendered_prev = Vec3::Zero();
    Vec3 f_candidate = Vec3::Zero();
  };

  /// The parameter table of the `passivity:` scenario section.
  static ParamTable param_table();
  /// Validates values for one side; throws ConfigError naming the key.
  static Params configure(const ParamValues& values, int rate_hz, Side side);
  /// A zeroed state.
  static State make_state() noexcept { return {}; }
  /// "off", "po_pc", "tdpa".
  static const char* to_string(Mode m) noexcept;

  /// TDPA: the other side's cumulative input energy `energy_in` arrived (newest packet). The
  /// budget only grows: a reordered or repeated packet cannot lower it. No effect in po_pc.
  static void receive(const Params& p, State& s, double energy_in) noexcept;

  /// Master port (impedance type): books the energy of the last tick, then the PC adds the
  /// damper -alpha v (v the stylus velocity) when the candidate force would deliver more energy
  /// in the next tick than the budget allows: alpha = (f.v dt - (budget - e_out)) / (|v|^2 dt),
  /// capped by max_damping and max_force. In po_pc the budget is the port's own input, so this
  /// is Ryu-Hannaford's alpha = -E_obs / (dt |v|^2) with E_obs the observed energy after f.
  /// Returns the corrected force.
  static Vec3 step_master(const Params& p, State& s, const MasterInputs& in) noexcept;

  /// Remote port (admittance type, tdpa only): books the energy of the last reference step with
  /// the exerted force `f_exerted` (R_b), then limits the step toward `p_ref` so that the energy
  /// it would deliver to the remote plant stays within the budget (scale in [0, 1]; the
  /// withheld energy is the PC's dissipation). Steps that take energy back from the plant pass
  /// unchanged, so a reference that lagged behind catches up as soon as energy allows (no
  /// permanent drift). Returns the reference to feed the controller.
  static Vec3 step_remote(const Params& p, State& s, const Vec3& p_ref,
                          const Vec3& f_exerted) noexcept;

  /// Restarts the remote reference at `p` without booking energy (controlled stop, new
  /// engagement epoch: the controller re-aligns there).
  static void realign(State& s, const Vec3& p) noexcept;

  /// The observed energy of the port: budget - e_out (po_pc: Ryu-Hannaford's E_obs = e_in -
  /// e_out; tdpa: the received input minus this side's output). >= 0 means passive.
  static double observed(const State& s) noexcept { return s.budget - s.e_out; }
};

}  // namespace teleop
