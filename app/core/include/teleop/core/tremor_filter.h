#pragma once
/// \file The paper's O(1) moving-average tremor filter (§II-B):
///   c(i) = c(i-1) + p(i) - p(i-n),  p_h(i) = c(i) / m,  m = min(i, n).
/// The running sum is kept in 64-bit fixed point (2^-42 m, about 0.23 pm): additions and
/// subtractions are then exact, so the sum never drifts however long the run (a floating-point
/// running sum accumulates rounding error without bound). Inputs are clamped to +-100 m.
#include <array>
#include <cstdint>
#include <vector>

#include "teleop/core/param.h"
#include "teleop/core/types.h"

namespace teleop {

/// Moving average of a 3-vector over the last n samples.
class TremorFilter {
 public:
  /// Validated parameters.
  struct Params {
    int window = 50;  ///< n, samples
  };
  /// Ring buffer and running sum, sized by make_state().
  struct State {
    std::vector<std::array<std::int64_t, 3>> ring;
    std::array<std::int64_t, 3> sum{};
    int head = 0;   ///< next slot to overwrite
    int count = 0;  ///< m, samples currently in the window
  };

  /// The parameter table of the `filter:` scenario section (shared with OrientationFilter).
  static ParamTable param_table();
  static Params configure(const ParamValues& values);
  /// Allocates the ring for `p.window` samples.
  static State make_state(const Params& p);
  /// Empties the window (used when teleoperation engages).
  static void reset(State& s) noexcept;
  /// Adds `sample` and returns the mean of the last m <= n samples.
  static Vec3 step(const Params& p, State& s, const Vec3& sample) noexcept;

  /// Fixed-point resolution of the running sum (m per unit).
  static constexpr double kScale = 4398046511104.0;  // 2^42
};

}  // namespace teleop
