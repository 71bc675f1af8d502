#pragma once
/// \file Parameters of the simulated operator (hand, handwriting intent, pressing behaviour,
/// perception, the population its traits are drawn from) and of the haptic device model. Values and
/// their sources are documented in docs/operator.md.
#include <cstdint>
#include <string>

#include "teleop/core/param.h"
#include "teleop/core/types.h"
#include "teleop/operator/population.h"

namespace teleop::op {

/// Hand-arm mass at the stylus tip (stiffness and damping are drawn per operator).
struct HandParams {
  double mass = 0.4;  ///< effective endpoint mass of fingers/hand/forearm (kg)
};

/// Handwriting intent (speed and letter size are drawn per operator).
struct WritingParams {
  std::string text = "ACG";
  std::string font = "futural";
  double lift_height = 0.005;              ///< pen lift above the felt surface between strokes (m)
  double settle_time = 0.3;                ///< still time before engaging and starting to write (s)
  double dwell_time = 0.08;                ///< pause after touchdown before the stroke starts (s)
  bool repeat = false;                     ///< write the text again and again (soak runs)
  Vec3 start = Vec3(-0.045, -0.015, 0.0);  ///< start stylus position = text baseline-left (m)
};

/// Pressing behaviour shared by every operator (targets, gain and push are drawn).
struct PressParams {
  double approach_speed = 0.1;     ///< largest speed of the intended point into the board (m/s)
  double retract_speed = 0.08;     ///< largest speed of the intended point away (m/s)
  double contact_threshold = 0.5;  ///< felt force taken as "touching" (N)
};

/// What the operator sees of the remote scene and how the grip reacts to a vibrating stylus.
/// The felt vibration is the rate of reversals of the felt normal force by more than
/// `vibration_hysteresis`: a stylus that kicks back and forth, not a single touchdown step.
struct PerceptionParams {
  bool vision = true;                 ///< watches the remote tool (delayed by the drawn delay)
  double approach_time = 0.15;        ///< seen height / speed while descending onto it (s)
  double touchdown_speed = 0.01;      ///< approach speed kept at the surface (m/s)
  double vibration_hysteresis = 1.0;  ///< felt-force swing that counts as a reversal (N)
  double vibration_onset = 10.0;      ///< reversal rate where the grip starts to stiffen (1/s)
  double vibration_full = 20.0;       ///< reversal rate of full stiffening (1/s)
  double vibration_time = 1.0;        ///< averaging time of the reversal rate (s)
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
  /// device model is off (see no_device_model()) and the operator aims for the freehand force.
  bool freehand = false;
  HandParams hand;
  WritingParams writing;
  PressParams press;
  PerceptionParams perception;
  Population population;
  DeviceParams device;
};

/// The parameter table (names, units, ranges, defaults, descriptions).
ParamTable operator_param_table();

/// Reads and cross-validates values; throws ConfigError naming the offending key.
OperatorParams parse_operator_params(const ParamValues& values);

/// The "device" of freehand mode: no force clamp, thermal limit, encoder quantisation,
/// sample-and-hold, apparent mass or end stops (the hand holds a pen, the board senses the force).
DeviceParams no_device_model(double control_rate_hz) noexcept;

/// Operator `seed` of the population (draw_operator()).
TrialDraw draw_trial(const OperatorParams& p, std::uint64_t seed) noexcept;

}  // namespace teleop::op
