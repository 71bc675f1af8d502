#pragma once
/// \file Model of a Touch-class impedance haptic device: force clamping (peak and a thermal
/// continuous-force limit), encoder quantisation, mechanical end stops.
#include "teleop/core/types.h"
#include "teleop/operator/params.h"

namespace teleop::op {

/// Device hardware model. noexcept, allocation-free after construction.
class HapticDeviceModel {
 public:
  HapticDeviceModel(const DeviceParams& p, double dt) noexcept : p_(p), dt_(dt) {}

  /// Force actually rendered for a command: non-finite commands render nothing; the magnitude is
  /// clamped to the current limit keeping the direction, like the device driver does. Updates
  /// the thermal (RMS) state with the rendered force.
  Vec3 render(const Vec3& command) noexcept;
  /// Current force limit (N): peak_force, folded back to continuous_force as the RMS force over
  /// thermal_time_constant rises from 80 % to 100 % of continuous_force.
  double current_limit() const noexcept;
  /// True when the last render() scaled the command down.
  bool clamped() const noexcept { return clamped_; }
  /// Encoder reading of a position (quantised to the resolution).
  Vec3 quantize(const Vec3& x) const noexcept;
  /// Force of the mechanical end stops on the stylus at x, v (zero inside the workspace).
  Vec3 end_stop_force(const Vec3& x, const Vec3& v) const noexcept;
  const DeviceParams& params() const noexcept { return p_; }

 private:
  DeviceParams p_;
  double dt_;
  double mean_square_ = 0.0;  ///< low-passed |F|^2
  bool clamped_ = false;
};

}  // namespace teleop::op
