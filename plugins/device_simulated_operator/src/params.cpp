#include "teleop/operator/params.h"

#include <cmath>
#include <numbers>

namespace teleop::op {

ParamTable operator_param_table() {
  const OperatorParams d;  // the defaults live in params.h and population.cpp
  const auto& w = d.writing;
  const auto& p = d.press;
  const auto& e = d.perception;
  const auto& v = d.device;
  ParamTable table = {
      string_param("mode", "device", {"device", "freehand"},
                   "device: the hand holds the stylus of the haptic device model and aims for "
                   "population.target_force * population.device_force_ratio; freehand: a pen on "
                   "a force-sensed board, device model off (no force limit, encoder, end stops, "
                   "apparent mass), aims for population.target_force"),
      string_param("text", w.text, {}, "Text to write, as single-stroke Hershey glyphs"),
      string_param("font", w.font, {"futural", "rowmans", "scripts", "cursive"},
                   "Single-stroke Hershey font (hershey-fonts-data)"),
      scalar_param("lift_height", "m", w.lift_height, 0.0, 0.05,
                   "Pen lift above the felt surface between strokes"),
      scalar_param("settle_time", "s", w.settle_time, 0.0, 10.0,
                   "Still time before engaging and starting to write"),
      scalar_param("dwell_time", "s", w.dwell_time, 0.0, 2.0,
                   "Pause after touchdown before the stroke starts"),
      bool_param("repeat", w.repeat,
                 "After the last stroke, write the text again over the first (soak runs)"),
      vec3_param("start", "m", w.start, -1.0, 1.0,
                 "Start stylus position in H_b; the text's baseline-left corner (x, y board "
                 "plane, z board normal towards the operator)"),
      scalar_param("hand.mass", "kg", d.hand.mass, 0.01, 5.0, "Effective hand-arm mass at the tip"),
      scalar_param("press.approach_speed", "m/s", p.approach_speed, 0.001, 1.0,
                   "Largest speed of the intended point towards the board"),
      scalar_param("press.retract_speed", "m/s", p.retract_speed, 0.001, 1.0,
                   "Largest speed of the intended point away from the board"),
      scalar_param("press.contact_threshold", "N", p.contact_threshold, 0.01, 10.0,
                   "Felt force the operator takes as touching the surface"),
      bool_param("perception.vision", e.vision,
                 "The operator watches the remote tool (a camera view delayed by "
                 "population.vision_delay): a stroke starts once the tool is seen touching, a "
                 "lift ends once it is seen off the surface"),
      scalar_param("perception.approach_time", "s", e.approach_time, 0.01, 5.0,
                   "Visually guided approach: while descending, the intended speed stays below "
                   "touchdown_speed + seen tip height / approach_time"),
      scalar_param("perception.touchdown_speed", "m/s", e.touchdown_speed, 0.001, 1.0,
                   "Approach speed the operator keeps when the tool is seen at the surface"),
      scalar_param("perception.vibration_hysteresis", "N", e.vibration_hysteresis, 0.01, 10.0,
                   "Swing of the felt force that counts as one reversal of a vibrating stylus"),
      scalar_param("perception.vibration_onset", "1/s", e.vibration_onset, 0.0, 100.0,
                   "Felt-force reversal rate where the grip starts to stiffen"),
      scalar_param("perception.vibration_full", "1/s", e.vibration_full, 0.1, 200.0,
                   "Reversal rate at which the grip is stiffened by population.grip_stiffening"),
      scalar_param("perception.vibration_time", "s", e.vibration_time, 0.01, 5.0,
                   "Averaging time of the reversal rate"),
      vec3_param("device.workspace", "m", v.workspace, 0.001, 2.0,
                 "Device workspace box extents (x, y, z)"),
      vec3_param("device.workspace_center", "m", v.workspace_center, -1.0, 1.0,
                 "Centre of the workspace box in H_b"),
      scalar_param("device.peak_force", "N", v.peak_force, 0.0, 100.0,
                   "Peak force the device renders"),
      scalar_param("device.continuous_force", "N", v.continuous_force, 0.0, 100.0,
                   "RMS force the device sustains"),
      scalar_param("device.thermal_time_constant", "s", v.thermal_time_constant, 0.0, 600.0,
                   "Averaging time of the continuous-force limit (0 disables it)"),
      scalar_param("device.resolution", "m", v.resolution, 0.0, 0.01,
                   "Position resolution (quantisation step)"),
      scalar_param("device.rate", "Hz", v.rate, 1.0, 10000.0, "Device servo/sample rate"),
      scalar_param("device.apparent_mass", "kg", v.apparent_mass, 0.0, 5.0,
                   "Apparent mass of the stylus/linkage at the tip"),
      scalar_param("device.stop_stiffness", "N/m", v.stop_stiffness, 0.0, 1e5,
                   "Stiffness of the mechanical end stops at the workspace boundary"),
  };
  for (ParamSpec& spec : population_param_table()) table.push_back(std::move(spec));
  return table;
}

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
  for (const ParamSpec& spec : operator_param_table()) {
    const std::string err = check_value(spec, values.get(spec.name));
    if (!err.empty()) throw ConfigError("parameter '" + spec.name + "': " + err);
  }
  OperatorParams o;
  o.freehand = values.text("mode") == "freehand";
  auto& w = o.writing;
  w.text = values.text("text");
  w.font = values.text("font");
  w.lift_height = values.scalar("lift_height");
  w.settle_time = values.scalar("settle_time");
  w.dwell_time = values.scalar("dwell_time");
  w.repeat = values.flag("repeat");
  w.start = values.vec3("start");
  o.hand.mass = values.scalar("hand.mass");
  auto& p = o.press;
  p.approach_speed = values.scalar("press.approach_speed");
  p.retract_speed = values.scalar("press.retract_speed");
  p.contact_threshold = values.scalar("press.contact_threshold");
  auto& e = o.perception;
  e.vision = values.flag("perception.vision");
  e.approach_time = values.scalar("perception.approach_time");
  e.touchdown_speed = values.scalar("perception.touchdown_speed");
  e.vibration_hysteresis = values.scalar("perception.vibration_hysteresis");
  e.vibration_onset = values.scalar("perception.vibration_onset");
  e.vibration_full = values.scalar("perception.vibration_full");
  e.vibration_time = values.scalar("perception.vibration_time");
  o.population = parse_population(values);
  auto& v = o.device;
  v.workspace = values.vec3("device.workspace");
  v.workspace_center = values.vec3("device.workspace_center");
  v.peak_force = values.scalar("device.peak_force");
  v.continuous_force = values.scalar("device.continuous_force");
  v.thermal_time_constant = values.scalar("device.thermal_time_constant");
  v.resolution = values.scalar("device.resolution");
  v.rate = values.scalar("device.rate");
  v.apparent_mass = values.scalar("device.apparent_mass");
  v.stop_stiffness = values.scalar("device.stop_stiffness");

  if (v.continuous_force > v.peak_force) {
    throw ConfigError("parameter 'device.continuous_force' must not exceed 'device.peak_force'");
  }
  if (e.vibration_onset >= e.vibration_full) {
    throw ConfigError(
        "parameter 'perception.vibration_onset' must stay below 'perception.vibration_full'");
  }
  // Every operator the population can draw must be valid, so the checks use the ranges' ends.
  const Population& pop = o.population;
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
