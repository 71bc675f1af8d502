#include "teleop/operator/params.h"

#include <cmath>
#include <numbers>

#include "teleop/core/param_fields.h"

namespace teleop::op {

namespace {

ParamFields<WritingParams> writing_fields() {
  using W = WritingParams;
  return {
      field("text", &W::text, {}, "Text to write, as single-stroke Hershey glyphs"),
      field("font", &W::font, {"futural", "rowmans", "scripts", "cursive"},
            "Single-stroke Hershey font (hershey-fonts-data)"),
      field("lift_height", "m", &W::lift_height, 0.0, 0.05,
            "Pen lift above the felt surface between strokes"),
      field("settle_time", "s", &W::settle_time, 0.0, 10.0,
            "Still time before engaging and starting to write"),
      field("dwell_time", "s", &W::dwell_time, 0.0, 2.0,
            "Pause after touchdown before the stroke starts"),
      field("repeat", &W::repeat,
            "After the last stroke, write the text again over the first (soak runs)"),
      field("start", "m", &W::start, -1.0, 1.0,
            "Start stylus position in H_b; the text's baseline-left corner (x, y board plane, z "
            "board normal towards the operator)"),
  };
}

ParamFields<PressParams> press_fields() {
  using P = PressParams;
  return {
      field("press.approach_speed", "m/s", &P::approach_speed, 0.001, 1.0,
            "Largest speed of the intended point towards the board"),
      field("press.retract_speed", "m/s", &P::retract_speed, 0.001, 1.0,
            "Largest speed of the intended point away from the board"),
      field("press.contact_threshold", "N", &P::contact_threshold, 0.01, 10.0,
            "Felt force the operator takes as touching the surface"),
  };
}

ParamFields<PerceptionParams> perception_fields() {
  using E = PerceptionParams;
  return {
      field("perception.vision", &E::vision,
            "The operator watches the remote tool (a camera view delayed by "
            "population.vision_delay): a stroke starts once the tool is seen touching, a lift "
            "ends once it is seen off the surface"),
      field("perception.approach_time", "s", &E::approach_time, 0.01, 5.0,
            "Visually guided approach: while descending, the intended speed stays below "
            "touchdown_speed + seen tip height / approach_time"),
      field("perception.touchdown_speed", "m/s", &E::touchdown_speed, 0.001, 1.0,
            "Approach speed the operator keeps when the tool is seen at the surface"),
      field("perception.vibration_hysteresis", "N", &E::vibration_hysteresis, 0.01, 10.0,
            "Swing of the felt force that counts as one reversal of a vibrating stylus"),
      field("perception.vibration_onset", "1/s", &E::vibration_onset, 0.0, 100.0,
            "Felt-force reversal rate where the grip starts to stiffen"),
      field("perception.vibration_full", "1/s", &E::vibration_full, 0.1, 200.0,
            "Reversal rate at which the grip is stiffened by population.grip_stiffening"),
      field("perception.vibration_time", "s", &E::vibration_time, 0.01, 5.0,
            "Averaging time of the reversal rate"),
  };
}

ParamFields<DeviceParams> device_fields() {
  using V = DeviceParams;
  return {
      field("device.workspace", "m", &V::workspace, 0.001, 2.0,
            "Device workspace box extents (x, y, z)"),
      field("device.workspace_center", "m", &V::workspace_center, -1.0, 1.0,
            "Centre of the workspace box in H_b"),
      field("device.peak_force", "N", &V::peak_force, 0.0, 100.0, "Peak force the device renders"),
      field("device.continuous_force", "N", &V::continuous_force, 0.0, 100.0,
            "RMS force the device sustains"),
      field("device.thermal_time_constant", "s", &V::thermal_time_constant, 0.0, 600.0,
            "Averaging time of the continuous-force limit (0 disables it)"),
      field("device.resolution", "m", &V::resolution, 0.0, 0.01,
            "Position resolution (quantisation step)"),
      field("device.rate", "Hz", &V::rate, 1.0, 10000.0, "Device servo/sample rate"),
      field("device.apparent_mass", "kg", &V::apparent_mass, 0.0, 5.0,
            "Apparent mass of the stylus/linkage at the tip"),
      field("device.stop_stiffness", "N/m", &V::stop_stiffness, 0.0, 1e5,
            "Stiffness of the mechanical end stops at the workspace boundary"),
  };
}

ParamFields<OperatorParams> operator_fields() {
  using O = OperatorParams;
  return join<O>({
      {choice_field("mode", &O::freehand, {{"device", false}, {"freehand", true}},
                    "device: the hand holds the stylus of the haptic device model and aims for "
                    "population.target_force * population.device_force_ratio; freehand: a pen on "
                    "a force-sensed board, device model off (no force limit, encoder, end stops, "
                    "apparent mass), aims for population.target_force")},
      nested(&O::writing, writing_fields()),
      nested(&O::hand, ParamFields<HandParams>{field("hand.mass", "kg", &HandParams::mass, 0.01,
                                                     5.0, "Effective hand-arm mass at the tip")}),
      nested(&O::press, press_fields()),
      nested(&O::perception, perception_fields()),
      nested(&O::device, device_fields()),
      nested(&O::population, population_fields()),
  });
}

}  // namespace

ParamTable operator_param_table() { return param_table(operator_fields()); }

namespace {
/// The [low, most likely, high] of trait `name`.
const Vec3& range_of(const Population& pop, const char* name) {
  const auto& table = trait_table();
  for (std::size_t i = 0; i < table.size(); ++i)
    if (std::string(table[i].name) == name) return pop.ranges[i];
  throw ConfigError(std::string("unknown trait '") + name + "'");
}
}  // namespace

OperatorParams parse_operator_params(const ParamValues& values) {
  const OperatorParams o = read_params("device.simulated_operator", operator_fields(), values);
  const auto& e = o.perception;
  const auto& v = o.device;
  const Population& pop = o.population;
  check_population(pop);
  if (v.continuous_force > v.peak_force) {
    throw ConfigError("parameter 'device.continuous_force' must not exceed 'device.peak_force'");
  }
  if (e.vibration_onset >= e.vibration_full) {
    throw ConfigError(
        "parameter 'perception.vibration_onset' must stay below 'perception.vibration_full'");
  }
  // Every operator the population can draw must be valid, so the checks use the ranges' ends.
  if (range_of(pop, "gain").z() * range_of(pop, "delay").z() >= 1.5) {
    throw ConfigError(
        "parameter 'population.gain': its high end times population.delay's high end must stay "
        "below 1.5 (the delayed force loop would oscillate)");
  }
  if (range_of(pop, "target_force").z() > range_of(pop, "max_push").x()) {
    throw ConfigError(
        "parameter 'population.target_force': its high end must not exceed "
        "population.max_push's low end (an operator would aim for more than they can push)");
  }
  return o;
}

DeviceParams no_device_model(double control_rate_hz) noexcept {
  DeviceParams v;
  v.workspace = Vec3::Constant(1e6);  // no end stops
  v.workspace_center = Vec3::Zero();
  v.peak_force = v.continuous_force = 1e9;  // no force clamp (the Device interface's "none")
  v.thermal_time_constant = 0.0;
  v.resolution = 0.0;        // exact position
  v.rate = control_rate_hz;  // sampled every tick
  v.apparent_mass = 0.0;
  v.stop_stiffness = 0.0;
  return v;
}

TrialDraw draw_trial(const OperatorParams& p, std::uint64_t seed) noexcept {
  return draw_operator(p.population, seed);
}

}  // namespace teleop::op
