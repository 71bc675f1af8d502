#pragma once
/// \file The wrist force/torque sensor. It reports what a real sensor between flange and tool
/// reads, expressed in the sensor frame (= tool tip frame, z from flange to tip): the wrench the
/// tool exerts on the sensor, i.e. contact force + tool weight - tool inertia forces,
///   f = R^T (F_c + m (g - a_c)),   tau = c x f_gi - (I alpha + w x I w) + r_P x F_c,
/// with c the tool centre of mass in the sensor frame. A controller that subtracts m R^T g and
/// c x m R^T g is left with the contact wrench (plus inertia, noise and bias). Allocation-free.
#include <cstdint>

#include "teleop/core/types.h"

namespace teleop::sim {

/// The rigid tool carried by the sensor.
struct ToolParams {
  double mass = 0.3;             ///< holder + chalk (kg)
  Vec3 com = Vec3(0, 0, -0.07);  ///< centre of mass in the sensor (tip) frame (m)
  double length = 0.15;          ///< flange to chalk tip along the flange z axis (m)
  double radius = 0.02;          ///< holder radius, used for the inertia (m)
  double tip_radius = 0.005;     ///< radius of the chalk tip sphere (m)
  /// Inertia about the centre of mass, sensor axes: solid cylinder (radius, length) along z.
  Mat3 inertia() const noexcept;
};

/// Sensor imperfections.
struct SensorParams {
  double noise_std = 0.05;           ///< white noise on each force axis (N)
  double torque_noise_std = 0.0025;  ///< white noise on each torque axis (N m)
  Vec3 bias = Vec3::Zero();          ///< constant force offset (N)
  Vec3 torque_bias = Vec3::Zero();   ///< constant torque offset (N m)
  double rate_hz = 1000.0;           ///< sample rate; readings are held between samples
};

/// Tool motion and contact at one instant, base frame.
struct ToolKinematics {
  Mat3 R = Mat3::Identity();          ///< sensor frame -> base
  Vec3 a_com = Vec3::Zero();          ///< acceleration of the tool centre of mass (m/s^2)
  Vec3 omega = Vec3::Zero();          ///< angular velocity (rad/s)
  Vec3 alpha = Vec3::Zero();          ///< angular acceleration (rad/s^2)
  Vec3 contact_force = Vec3::Zero();  ///< force of the board on the tool (N)
  Vec3 contact_arm = Vec3::Zero();    ///< contact point minus sensor origin (m)
};

/// Noise-free physical reading, sensor frame.
Wrench ideal_reading(const ToolParams& tool, const Vec3& gravity, const ToolKinematics& k) noexcept;

/// Sampled, biased, noisy sensor. Deterministic for a given seed.
class FtSensor {
 public:
  FtSensor(const ToolParams& tool, const SensorParams& params, const Vec3& gravity,
           std::uint64_t seed);
  /// Reading at time t (s). A new sample is taken when t crosses a sample instant.
  const Wrench& read(double t, const ToolKinematics& k) noexcept;
  const Wrench& last() const noexcept { return held_; }

 private:
  double gauss() noexcept;
  ToolParams tool_;
  SensorParams p_;
  Vec3 g_;
  std::uint64_t rng_;
  long long sample_index_ = -1;
  bool have_spare_ = false;
  double spare_ = 0.0;
  Wrench held_;
};

}  // namespace teleop::sim
