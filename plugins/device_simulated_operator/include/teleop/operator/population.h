#pragma once
/// \file The population of simulated operators: every trait that differs between people is one
/// scenario key `population.<trait>` holding a three-point estimate [low, most likely, high], and
/// trial k of every scenario draws operator k from them (the same seed gives the same person in
/// freehand, A, B, C, ...). Setting [x, x, x] pins a trait. One table (trait_table()) is the
/// source of the keys, their validation, the draw and the traits a trial reports. Values and
/// sources: docs/operator.md.
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "teleop/core/param_fields.h"
#include "teleop/core/types.h"

namespace teleop::op {

/// One operator, drawn per trial.
struct TrialDraw {
  double target_force = 8.0;         ///< felt force aimed at writing freehand (N)
  double device_force_ratio = 0.5;   ///< share of it aimed at on the haptic device (-)
  double gain = 4.0;                 ///< integral gain of the felt-force regulation (1/s)
  double max_push = 20.0;            ///< largest pushing force of the hand (N)
  double hand_stiffness = 400.0;     ///< hand-arm endpoint stiffness (N/m)
  double hand_damping = 12.0;        ///< hand-arm endpoint damping (N s/m)
  double delay = 0.2;                ///< reaction delay to felt force (s)
  double vision_delay = 0.075;       ///< delay of the operator's view of the remote tool (s)
  double grip_stiffening = 1.5;      ///< hand stiffness factor on a vibrating stylus (-)
  double tremor_freq = 10.0;         ///< Hz
  double tremor_amp = 75e-6;         ///< free-hand tremor displacement amplitude (m)
  double speed = 0.06;               ///< mean pen speed (m/s)
  double letter_height = 0.03;       ///< cap height (m)
  Vec3 tremor_phase = Vec3::Zero();  ///< rad, per axis (not a reported trait)

  /// Felt force aimed at on the haptic device: target_force * device_force_ratio (N).
  double target_force_device() const noexcept { return target_force * device_force_ratio; }
};

/// One drawn trait: its key under `population.`, unit, default three-point estimate, the
/// values a user may give, and where the draw goes.
struct TraitSpec {
  const char* name;
  const char* unit;
  double low, likely, high;  ///< default [low, most likely, high]
  double min, max;           ///< allowed range of each of the three numbers
  double TrialDraw::*field;
  const char* description;
};

/// Every drawn trait, in a fixed order.
const std::vector<TraitSpec>& trait_table();

/// The population's three-point estimates, one per trait_table() entry (x low, y likely, z high).
struct Population {
  std::vector<Vec3> ranges;
};

/// The `population.<trait>` parameters (vec3) generated from trait_table(), bound to
/// Population::ranges.
ParamFields<Population> population_fields();

/// Throws ConfigError naming the key unless low <= likely <= high for every trait.
void check_population(const Population& p);

/// Draws one operator: each trait from the triangular distribution of its three-point estimate,
/// on its own stream (SplitMix64 of the seed and the trait's name), so adding a trait changes
/// no other trait's draw. Deterministic; pinned traits ([x, x, x]) draw exactly x.
TrialDraw draw_operator(const Population& pop, std::uint64_t seed) noexcept;

/// The drawn traits by name (trait_table() order, then target_force_device), for the run's
/// metrics and the batch's results.csv.
std::vector<std::pair<std::string, double>> trait_values(const TrialDraw& d);

/// Inverse CDF of the triangular distribution on [lo, hi] with mode `mode` at u in [0, 1].
double triangular(double lo, double mode, double hi, double u) noexcept;

}  // namespace teleop::op
