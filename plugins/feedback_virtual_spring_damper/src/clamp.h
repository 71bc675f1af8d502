#pragma once
// Private helper: scales `f` down to `limit` (keeping its direction); non-finite -> zero.
#include <algorithm>
#include <cmath>

#include "teleop/core/blocks.h"

namespace teleop::detail_feedback {

inline void clamp_to_limit(const Vec3& f, double param_limit, double device_limit,
                           FeedbackOutputs& out) noexcept {
  const double limit = std::max(0.0, std::min(param_limit, device_limit));
  out.clamped = false;
  if (!all_finite(f)) {
    out.force_device.setZero();
    out.clamped = true;
    return;
  }
  const double n = f.norm();
  if (n > limit) {
    out.force_device = n > 0.0 ? Vec3(f * (limit / n)) : Vec3::Zero();
    out.clamped = true;
  } else {
    out.force_device = f;
  }
}

}  // namespace teleop::detail_feedback
