#include "teleop/operator/haptic_device.h"

#include <algorithm>
#include <cmath>

namespace teleop::op {

double HapticDeviceModel::current_limit() const noexcept {
  if (p_.thermal_time_constant <= 0.0) return p_.peak_force;
  // Motor-heating model: full peak force while the RMS force stays below 80 % of the continuous
  // rating, then a linear fold-back that reaches continuous_force at an RMS of continuous_force,
  // so a sustained command settles at the continuous rating.
  const double rms = std::sqrt(mean_square_);
  const double knee = 0.8 * p_.continuous_force;
  if (rms <= knee) return p_.peak_force;
  if (rms >= p_.continuous_force) return p_.continuous_force;
  const double u = (rms - knee) / (p_.continuous_force - knee);
  return p_.peak_force + u * (p_.continuous_force - p_.peak_force);
}

Vec3 HapticDeviceModel::render(const Vec3& command) noexcept {
  Vec3 f = command.allFinite() ? command : Vec3::Zero();
  const double limit = current_limit();
  const double n = f.norm();
  clamped_ = n > limit;
  if (clamped_) f *= limit / n;
  if (p_.thermal_time_constant > 0.0) {
    const double a = std::min(1.0, dt_ / p_.thermal_time_constant);
    mean_square_ += a * (f.squaredNorm() - mean_square_);
  }
  return f;
}

Vec3 HapticDeviceModel::quantize(const Vec3& x) const noexcept {
  if (p_.resolution <= 0.0) return x;
  Vec3 q;
  for (int i = 0; i < 3; ++i) q[i] = std::round(x[i] / p_.resolution) * p_.resolution;
  return q;
}

Vec3 HapticDeviceModel::end_stop_force(const Vec3& x, const Vec3& v) const noexcept {
  Vec3 f = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    const double half = 0.5 * p_.workspace[i];
    const double d = x[i] - p_.workspace_center[i];
    const double over = d > half ? d - half : (d < -half ? d + half : 0.0);
    if (over != 0.0) {
      // Stiff stop with a little damping (0.5 % of critical for a 0.5 kg hand is ~1 N s/m).
      f[i] = -p_.stop_stiffness * over - 5.0 * v[i];
    }
  }
  return f;
}

}  // namespace teleop::op
