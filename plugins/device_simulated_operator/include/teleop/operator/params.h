#pragma once
/// \file Parameters of the simulated operator (hand, handwriting intent, pressing behaviour,
/// tremor) and of the haptic device model, with the per-trial random draw. Values and their
/// sources are documented in docs/operator.md.
#include <cstdint>
#include <string>

#include "teleop/core/param.h"
#include "teleop/core/types.h"

namespace teleop::op {

/// Mass-spring-damper impedance of the hand-arm holding the stylus (isotropic, at the tip).
struct HandParams {
  double mass = 0.4;         ///< effective endpoint mass of fingers/hand/forearm (kg)
  double damping = 12.0;     ///< endpoint damping (N s/m)
  double stiffness = 400.0;  ///< endpoint stiffness around the intended point (N/m)
};

/// Handwriting intent.
struct WritingParams {
  std::string text = "ACG";
  std::string font = "futural";
  double letter_height = 0.03;             ///< cap height (m)
  double speed = 0.06;                     ///< mean pen speed along a stroke (m/s)
  double lift_height = 0.005;              ///< pen lift above the felt surface between strokes (m)
  double settle_time = 0.3;                ///< still time before engaging and starting to write (s)
  double dwell_time = 0.08;                ///< pause after touchdown before the stroke starts (s)
  bool repeat = false;                     ///< write the text again and again (soak runs)
  Vec3 start = Vec3(-0.045, -0.015, 0.0);  ///< start stylus position = text baseline-left (m)
};

/// Pressing behaviour: regulation of the felt board-normal force.
struct PressParams {
  double target_force = 8.0;         ///< felt force aimed at when writing on a real board (N)
  double target_force_device = 1.5;  ///< felt force aimed at on the haptic device (N)
  double gain = 4.0;               ///< integral force-regulation gain (1/s); keep gain*delay < pi/2
  double max_push = 20.0;          ///< largest pushing force the hand applies (N)
  double approach_speed = 0.1;     ///< largest speed of the intended point into the board (m/s)
  double retract_speed = 0.08;     ///< largest speed of the intended point away (m/s)
  double contact_threshold = 0.5;  ///< felt force taken as "touching" (N)
  double delay_min = 0.15;         ///< reaction delay range (s)
  double delay_max = 0.25;
};

/// Physiological tremor.
struct TremorParams {
  double freq_min = 8.0, freq_max = 12.0;    ///< Hz
  double amp_min = 50e-6, amp_max = 100e-6;  ///< free-hand displacement amplitude (m)
};

/// Per-trial variability (relative half-widths of uniform draws).
struct SpreadParams {
  double speed = 0.15;
  double target_force = 0.05;
};

/// Haptic device model (defaults: Geomagic/3D Systems Touch public specifications).
struct DeviceParams {
  Vec3 workspace = Vec3(0.16, 0.12, 0.07);      ///< box extents x, y, z (m)
  Vec3 workspace_center = Vec3(0.0, 0.0, 0.0);  ///< box centre in H_b (m)
  double peak_force = 3.3;                      ///< N
  double continuous_force = 0.88;               ///< N
  double thermal_time_constant = 20.0;          ///< s; 0 disables the continuous-force limit
  double resolution = 0.055e-3;                 ///< encoder position resolution (m)
  double rate = 1000.0;                         ///< servo rate (Hz)
  double apparent_mass = 0.045;                 ///< apparent mass at the tip (kg)
  double stop_stiffness = 3000.0;               ///< mechanical end-stop stiffness (N/m)
};

/// Everything the operator and device need.
struct OperatorParams {
  /// `mode: freehand`: the stylus is a pen on a force-sensed board, not a haptic device. The
  /// device model is off (see no_device_model()) and the operator aims for press.target_force.
  bool freehand = false;
  HandParams hand;
  WritingParams writing;
  PressParams press;
  TremorParams tremor;
  SpreadParams spread;
  DeviceParams device;
};

/// Values drawn once per trial from BlockContext::seed.
struct TrialDraw {
  double speed = 0.06;               ///< m/s
  double target_force = 8.0;         ///< N (freehand)
  double target_force_device = 1.5;  ///< N
  double delay = 0.2;                ///< s
  double tremor_freq = 10.0;         ///< Hz
  double tremor_amp = 75e-6;         ///< m
  Vec3 tremor_phase = Vec3::Zero();  ///< rad, per axis
};

/// The parameter table (names, units, ranges, defaults, descriptions).
ParamTable operator_param_table();

/// Reads and cross-validates values; throws ConfigError naming the offending key.
OperatorParams parse_operator_params(const ParamValues& values);

/// The "device" of freehand mode: no force clamp, thermal limit, encoder quantisation,
/// sample-and-hold, apparent mass or end stops (the hand holds a pen, the board senses the force).
DeviceParams no_device_model(double control_rate_hz) noexcept;

/// Deterministic per-trial draw from `seed`.
TrialDraw draw_trial(const OperatorParams& p, std::uint64_t seed) noexcept;

}  // namespace teleop::op
