#pragma once
/// \file Moving-window quaternion average (Markley, Cheng, Crassidis, Oshman 2007): the average
/// of q_1..q_m is the eigenvector of the largest eigenvalue of M = sum q_i q_i^T. M is kept as a
/// running sum over the same window as the position filter (exact, in fixed point, like
/// TremorFilter), so each tick is O(1). The eigenvector is found by power iteration warm-started
/// from the previous average (one or two iterations for the narrow spreads of hand motion), with
/// a bounded fallback to a full 4x4 symmetric eigen-solve; both are allocation-free.
/// The result is sign-consistent: it never flips to -q between ticks.
#include <array>
#include <cstdint>
#include <vector>

#include "teleop/core/tremor_filter.h"
#include "teleop/core/types.h"

namespace teleop {

/// Markley quaternion averaging over the last n samples.
class OrientationFilter {
 public:
  /// Shares the `filter:` section with TremorFilter.
  using Params = TremorFilter::Params;
  /// Running sum of the 10 distinct entries of q q^T and the ring of past entries.
  struct State {
    std::vector<std::array<std::int64_t, 10>> ring;
    std::array<std::int64_t, 10> sum{};
    int head = 0;
    int count = 0;
    Eigen::Vector4d last = Eigen::Vector4d(0, 0, 0, 1);  ///< previous average (x, y, z, w)
    bool has_last = false;
  };

  static State make_state(const Params& p);
  static void reset(State& s) noexcept;
  /// Adds `q` and returns the average of the last m <= n samples.
  static Quat step(const Params& p, State& s, const Quat& q) noexcept;

  /// Fixed-point resolution of the outer-product sums.
  static constexpr double kScale = 70368744177664.0;  // 2^46
};

/// The Markley average of `qs` by a full eigen-decomposition (reference for tests).
Quat markley_average(const std::vector<Quat>& qs);

}  // namespace teleop
