#include "teleop/sim/ft_sensor.h"

#include <cmath>

namespace teleop::sim {

Mat3 ToolParams::inertia() const noexcept {
  const double ia = 0.5 * mass * radius * radius;
  const double it = mass * (3.0 * radius * radius + length * length) / 12.0;
  return Vec3(it, it, ia).asDiagonal();
}

Wrench ideal_reading(const ToolParams& tool, const Vec3& gravity,
                     const ToolKinematics& k) noexcept {
  const Mat3 Rt = k.R.transpose();
  const Vec3 f_gi = Rt * (tool.mass * (gravity - k.a_com));  // weight minus inertia force
  const Vec3 w = Rt * k.omega;
  const Vec3 al = Rt * k.alpha;
  const Mat3 I = tool.inertia();
  Wrench out;
  out.force = f_gi + Rt * k.contact_force;
  out.torque =
      tool.com.cross(f_gi) - (I * al + w.cross(I * w)) + Rt * k.contact_arm.cross(k.contact_force);
  return out;
}

FtSensor::FtSensor(const ToolParams& tool, const SensorParams& params, const Vec3& gravity,
                   std::uint64_t seed)
    : tool_(tool), p_(params), g_(gravity), rng_(seed ^ 0x9E3779B97F4A7C15ull) {}

double FtSensor::gauss() noexcept {
  // SplitMix64 + Box-Muller: portable and bit-reproducible (std distributions are not).
  if (have_spare_) {
    have_spare_ = false;
    return spare_;
  }
  auto next = [this]() {
    std::uint64_t z = (rng_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (static_cast<double>(z >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  };
  const double u1 = next();
  const double u2 = next();
  const double rad = std::sqrt(-2.0 * std::log(u1));
  spare_ = rad * std::sin(2.0 * M_PI * u2);
  have_spare_ = true;
  return rad * std::cos(2.0 * M_PI * u2);
}

const Wrench& FtSensor::read(double t, const ToolKinematics& k) noexcept {
  const auto index = static_cast<long long>(std::floor(t * p_.rate_hz + 1e-9));
  if (index == sample_index_) return held_;
  sample_index_ = index;
  held_ = ideal_reading(tool_, g_, k);
  for (int i = 0; i < 3; ++i) held_.force[i] += p_.bias[i] + p_.noise_std * gauss();
  for (int i = 0; i < 3; ++i) held_.torque[i] += p_.torque_bias[i] + p_.torque_noise_std * gauss();
  return held_;
}

}  // namespace teleop::sim
