#include "teleop/operator/params.h"

#include <cmath>
#include <numbers>

namespace teleop::op {

ParamTable operator_param_table() {
  const OperatorParams d;  // the defaults live in params.h
  const auto& w = d.writing;
  const auto& h = d.hand;
  const auto& p = d.press;
  const auto& t = d.tremor;
  const auto& s = d.spread;
  const auto& v = d.device;
  return {
      string_param("mode", "device", {"device", "freehand"},
                   "device: the hand holds the stylus of the haptic device model and aims for "
                   "press.target_force_device; freehand: a pen on a force-sensed board, device "
                   "model off (no force limit, encoder, end stops, apparent mass), aims for "
                   "press.target_force"),
      string_param("text", w.text, {}, "Text to write, as single-stroke Hershey glyphs"),
      string_param("font", w.font, {"futural", "rowmans", "scripts", "cursive"},
                   "Single-stroke Hershey font (hershey-fonts-data)"),
      scalar_param("letter_height", "m", w.letter_height, 0.005, 0.1, "Cap height of the letters"),
      scalar_param("speed", "m/s", w.speed, 0.005, 0.5, "Mean pen speed along a stroke"),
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
      scalar_param("hand.mass", "kg", h.mass, 0.01, 5.0, "Effective hand-arm mass at the tip"),
      scalar_param("hand.damping", "N s/m", h.damping, 0.0, 200.0, "Hand-arm damping"),
      scalar_param("hand.stiffness", "N/m", h.stiffness, 10.0, 5000.0,
                   "Hand-arm stiffness around the intended point"),
      scalar_param("press.target_force", "N", p.target_force, 0.0, 50.0,
                   "Felt normal force aimed at when writing on a real board (freehand)"),
      scalar_param("press.target_force_device", "N", p.target_force_device, 0.0, 50.0,
                   "Felt normal force aimed at when holding the haptic device"),
      scalar_param("press.gain", "1/s", p.gain, 0.1, 6.0,
                   "Integral gain of the felt-force regulation (bounded: gain * delay < pi/2)"),
      scalar_param("press.max_push", "N", p.max_push, 0.0, 100.0,
                   "Largest pushing force of the hand along the board normal"),
      scalar_param("press.approach_speed", "m/s", p.approach_speed, 0.001, 1.0,
                   "Largest speed of the intended point towards the board"),
      scalar_param("press.retract_speed", "m/s", p.retract_speed, 0.001, 1.0,
                   "Largest speed of the intended point away from the board"),
      scalar_param("press.contact_threshold", "N", p.contact_threshold, 0.01, 10.0,
                   "Felt force the operator takes as touching the surface"),
      scalar_param("press.delay_min", "s", p.delay_min, 0.0, 1.0, "Shortest reaction delay"),
      scalar_param("press.delay_max", "s", p.delay_max, 0.0, 1.0, "Longest reaction delay"),
      scalar_param("tremor.freq_min", "Hz", t.freq_min, 0.0, 30.0, "Lowest tremor frequency"),
      scalar_param("tremor.freq_max", "Hz", t.freq_max, 0.0, 30.0, "Highest tremor frequency"),
      scalar_param("tremor.amp_min", "m", t.amp_min, 0.0, 1e-3, "Smallest tremor amplitude"),
      scalar_param("tremor.amp_max", "m", t.amp_max, 0.0, 1e-3, "Largest tremor amplitude"),
      scalar_param("spread.speed", "", s.speed, 0.0, 0.9,
                   "Relative half-width of the per-trial speed draw"),
      scalar_param("spread.target_force", "", s.target_force, 0.0, 0.9,
                   "Relative half-width of the per-trial target-force draw"),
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
}

namespace {
void require_order(double lo, double hi, const char* lo_key, const char* hi_key) {
  if (lo > hi) {
    throw ConfigError(std::string("parameter '") + lo_key + "' must not exceed '" + hi_key + "'");
  }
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
  w.letter_height = values.scalar("letter_height");
  w.speed = values.scalar("speed");
  w.lift_height = values.scalar("lift_height");
  w.settle_time = values.scalar("settle_time");
  w.dwell_time = values.scalar("dwell_time");
  w.repeat = values.flag("repeat");
  w.start = values.vec3("start");
  o.hand.mass = values.scalar("hand.mass");
  o.hand.damping = values.scalar("hand.damping");
  o.hand.stiffness = values.scalar("hand.stiffness");
  auto& p = o.press;
  p.target_force = values.scalar("press.target_force");
  p.target_force_device = values.scalar("press.target_force_device");
  p.gain = values.scalar("press.gain");
  p.max_push = values.scalar("press.max_push");
  p.approach_speed = values.scalar("press.approach_speed");
  p.retract_speed = values.scalar("press.retract_speed");
  p.contact_threshold = values.scalar("press.contact_threshold");
  p.delay_min = values.scalar("press.delay_min");
  p.delay_max = values.scalar("press.delay_max");
  auto& t = o.tremor;
  t.freq_min = values.scalar("tremor.freq_min");
  t.freq_max = values.scalar("tremor.freq_max");
  t.amp_min = values.scalar("tremor.amp_min");
  t.amp_max = values.scalar("tremor.amp_max");
  o.spread.speed = values.scalar("spread.speed");
  o.spread.target_force = values.scalar("spread.target_force");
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

  require_order(p.delay_min, p.delay_max, "press.delay_min", "press.delay_max");
  require_order(t.freq_min, t.freq_max, "tremor.freq_min", "tremor.freq_max");
  require_order(t.amp_min, t.amp_max, "tremor.amp_min", "tremor.amp_max");
  require_order(v.continuous_force, v.peak_force, "device.continuous_force", "device.peak_force");
  if (p.gain * p.delay_max >= 1.5) {
    throw ConfigError(
        "parameter 'press.gain': gain * press.delay_max must stay below 1.5 (the "
        "delayed force loop would oscillate)");
  }
  if (p.target_force > p.max_push) {
    throw ConfigError("parameter 'press.target_force' must not exceed 'press.max_push'");
  }
  if (p.target_force_device > p.max_push) {
    throw ConfigError("parameter 'press.target_force_device' must not exceed 'press.max_push'");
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

namespace {
/// SplitMix64 (Steele, Lea, Flood 2014): small, portable, fully specified.
struct SplitMix64 {
  std::uint64_t s;
  std::uint64_t next() noexcept {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double between(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }
  double around(double mid, double rel) noexcept { return mid * (1.0 + between(-rel, rel)); }
};
}  // namespace

TrialDraw draw_trial(const OperatorParams& p, std::uint64_t seed) noexcept {
  SplitMix64 rng{seed ^ 0x6F70657261746F72ull};  // "operator": own stream of the run seed
  TrialDraw d;
  d.speed = rng.around(p.writing.speed, p.spread.speed);
  const double force_factor = rng.around(1.0, p.spread.target_force);
  d.target_force = p.press.target_force * force_factor;
  d.target_force_device = p.press.target_force_device * force_factor;
  d.delay = rng.between(p.press.delay_min, p.press.delay_max);
  d.tremor_freq = rng.between(p.tremor.freq_min, p.tremor.freq_max);
  d.tremor_amp = rng.between(p.tremor.amp_min, p.tremor.amp_max);
  for (int i = 0; i < 3; ++i) d.tremor_phase[i] = rng.between(0.0, 2.0 * std::numbers::pi);
  return d;
}

}  // namespace teleop::op
