#include "teleop/spacemouse/rate_input.h"

#include <algorithm>
#include <cmath>

namespace teleop::spacemouse {

ParamFields<RateParams> rate_fields() {
  using P = RateParams;
  return {
      field("full_scale", "counts", &P::full_scale, 1.0, 1e5,
            "Raw libspnav value at full deflection of an axis"),
      field("deadband", "", &P::deadband, 0.0, 0.9,
            "Fraction of full scale ignored around rest on every axis"),
      field("translation_speed", "m/s", &P::translation_speed, 0.0, 2.0,
            "Stylus speed at full deflection"),
      field("rotation_speed", "rad/s", &P::rotation_speed, 0.0, 10.0,
            "Stylus angular speed at full twist (0 keeps the orientation fixed)"),
      field("workspace", "m", &P::workspace, 0.001, 10.0,
            "Box (x, y, z extents) around the start position the integrated stylus stays in"),
      field("engage_button", "", &P::engage_button, 0, 31,
            "Button that engages teleoperation (0 is the first button)"),
      choice_field("engage_mode", &P::toggle, {{"toggle", true}, {"hold", false}},
                   "toggle: each press engages/disengages; hold: engaged while pressed"),
  };
}

double RateInput::shape(double counts, double full_scale, double deadband) noexcept {
  const double u = std::clamp(counts / full_scale, -1.0, 1.0);
  const double a = std::abs(u);
  if (!(a > deadband)) return 0.0;  // also catches NaN
  const double s = (a - deadband) / (1.0 - deadband);
  return u < 0.0 ? -s : s;
}

void RateInput::on_motion(const std::array<int, 6>& c) noexcept {
  const double fs = p_.full_scale, db = p_.deadband;
  // libspnav (x right, y up, z away) -> H_b (x right, y up, z towards the user).
  lin_ = Vec3(shape(c[0], fs, db), shape(c[1], fs, db), -shape(c[2], fs, db));
  ang_ = Vec3(shape(c[3], fs, db), shape(c[4], fs, db), -shape(c[5], fs, db));
}

void RateInput::on_button(int number, bool press) noexcept {
  if (number != p_.engage_button) return;
  if (p_.toggle) {
    if (press) engaged_ = !engaged_;
  } else {
    engaged_ = press;
  }
}

void RateInput::advance(double dt) noexcept {
  if (!engaged_ || !(dt > 0.0)) return;
  Vec3 p = pose_.p + p_.translation_speed * dt * lin_;
  const Vec3 half = 0.5 * p_.workspace;
  pose_.p = p.cwiseMax(-half).cwiseMin(half);
  const Vec3 w = p_.rotation_speed * ang_;  // rad/s, H_b
  const double angle = w.norm() * dt;
  if (angle > 0.0) {
    // Rates are about the fixed device axes (the puck does not turn with the stylus).
    pose_.q = (Quat(Eigen::AngleAxisd(angle, w.normalized())) * pose_.q).normalized();
  }
}

}  // namespace teleop::spacemouse
