#include "teleop/operator/population.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace teleop::op {

const std::vector<TraitSpec>& trait_table() {
  // Three-point estimates [low, most likely, high]; sources in docs/operator.md.
  static const std::vector<TraitSpec> table = {
      {"target_force", "N", 5.5, 9.5, 12.5, 0.0, 50.0, &TrialDraw::target_force,
       "Felt force aimed at when writing freehand; most likely value calibrated on the paper's "
       "human, spread between people an assumption"},
      {"device_force_ratio", "", 0.15, 0.575, 1.0, 0.0, 1.0, &TrialDraw::device_force_ratio,
       "Share of the freehand force aimed at on the haptic device: 1 presses as hard as "
       "freehand, low values have adapted to the device (assumption)"},
      {"gain", "1/s", 3.0, 4.0, 5.0, 0.1, 6.0, &TrialDraw::gain,
       "Integral gain of the felt-force regulation (most likely value calibrated)"},
      {"max_push", "N", 15.0, 20.0, 30.0, 0.0, 100.0, &TrialDraw::max_push,
       "Largest pushing force of the hand along the board normal"},
      {"hand_stiffness", "N/m", 250.0, 400.0, 700.0, 10.0, 5000.0, &TrialDraw::hand_stiffness,
       "Hand-arm endpoint stiffness around the intended point (Mussa-Ivaldi 1985, Tsuji 1995)"},
      {"hand_damping", "N s/m", 7.0, 12.0, 18.0, 0.0, 200.0, &TrialDraw::hand_damping,
       "Hand-arm endpoint damping (Tsuji 1995)"},
      {"delay", "s", 0.15, 0.2, 0.25, 0.0, 1.0, &TrialDraw::delay,
       "Reaction delay to a change of the felt force"},
      {"vision_delay", "s", 0.05, 0.075, 0.1, 0.0, 1.0, &TrialDraw::vision_delay,
       "Delay of the operator's camera view of the remote tool"},
      {"grip_stiffening", "", 1.0, 1.5, 3.0, 1.0, 10.0, &TrialDraw::grip_stiffening,
       "Factor on the hand stiffness while the stylus vibrates (co-contraction; Burdet 2001, "
       "Radwin 1987)"},
      {"tremor_freq", "Hz", 8.0, 10.0, 12.0, 0.0, 30.0, &TrialDraw::tremor_freq,
       "Physiological tremor frequency (Elble & Koller 1990)"},
      {"tremor_amp", "m", 50e-6, 75e-6, 100e-6, 0.0, 1e-3, &TrialDraw::tremor_amp,
       "Physiological tremor displacement amplitude of the free hand"},
      {"speed", "m/s", 0.05, 0.06, 0.07, 0.005, 0.5, &TrialDraw::speed,
       "Mean pen speed along a stroke"},
      {"letter_height", "m", 0.025, 0.03, 0.035, 0.005, 0.1, &TrialDraw::letter_height,
       "Cap height of the letters the operator writes"},
  };
  return table;
}

ParamFields<Population> population_fields() {
  ParamFields<Population> out;
  const std::size_t n = trait_table().size();
  for (std::size_t i = 0; i < n; ++i) {
    const TraitSpec& t = trait_table()[i];
    ParamField<Population> f;
    f.spec = vec3_param(std::string("population.") + t.name, t.unit, Vec3(t.low, t.likely, t.high),
                        t.min, t.max,
                        std::string(t.description) +
                            "; [low, most likely, high] of a triangular draw, [x, x, x] pins it");
    f.store = [i, n](const ParamValue& v, Population& p) {
      p.ranges.resize(n, Vec3::Zero());
      param_io::assign(v, p.ranges[i]);
    };
    f.load = [i](const Population& p) { return param_io::value_of(p.ranges.at(i)); };
    out.push_back(std::move(f));
  }
  return out;
}

void check_population(const Population& p) {
  const auto& table = trait_table();
  for (std::size_t i = 0; i < table.size(); ++i) {
    const Vec3& r = p.ranges.at(i);
    if (!(r.x() <= r.y() && r.y() <= r.z())) {
      throw ConfigError("parameter 'population." + std::string(table[i].name) +
                        "': expected [low, most likely, high] with low <= most likely <= high");
    }
  }
}

double triangular(double lo, double mode, double hi, double u) noexcept {
  if (!(hi > lo)) return lo;
  const double w = hi - lo;
  const double f_mode = (mode - lo) / w;
  if (u < f_mode) return lo + std::sqrt(u * w * (mode - lo));
  return hi - std::sqrt((1.0 - u) * w * (hi - mode));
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
};

/// FNV-1a of a trait's name: the salt of its own stream.
std::uint64_t name_hash(const char* s) noexcept {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (; *s != '\0'; ++s) h = (h ^ static_cast<unsigned char>(*s)) * 0x100000001B3ull;
  return h;
}

}  // namespace

TrialDraw draw_operator(const Population& pop, std::uint64_t seed) noexcept {
  TrialDraw d;
  const auto& table = trait_table();
  for (std::size_t i = 0; i < table.size(); ++i) {
    SplitMix64 rng{seed ^ name_hash(table[i].name)};
    const Vec3& r = pop.ranges[i];
    d.*(table[i].field) = triangular(r.x(), r.y(), r.z(), rng.uniform());
  }
  SplitMix64 phase{seed ^ name_hash("tremor_phase")};
  for (int i = 0; i < 3; ++i) d.tremor_phase[i] = 2.0 * std::numbers::pi * phase.uniform();
  return d;
}

std::vector<std::pair<std::string, double>> trait_values(const TrialDraw& d) {
  std::vector<std::pair<std::string, double>> out;
  for (const TraitSpec& t : trait_table()) out.emplace_back(t.name, d.*(t.field));
  out.emplace_back("target_force_device", d.target_force_device());
  return out;
}

}  // namespace teleop::op
