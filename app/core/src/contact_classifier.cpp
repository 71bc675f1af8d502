#include "teleop/core/contact_classifier.h"

#include <cmath>

namespace teleop {

ParamTable ContactClassifier::param_table() {
  return {
      scalar_param("contact_threshold", "N", 0.5, 0.0, 1e3,
                   "contact begins when the measured force magnitude exceeds this"),
      scalar_param("release_threshold", "N", 0.3, 0.0, 1e3,
                   "contact ends when the measured force magnitude falls below this"),
      scalar_param("collision_window", "s", 0.05, 0.0, 10.0,
                   "time after contact onset classified as the collision transient"),
  };
}

ContactClassifier::Params ContactClassifier::configure(const ParamValues& values, int rate_hz) {
  Params p;
  p.contact_threshold = values.scalar("contact_threshold");
  p.release_threshold = values.scalar("release_threshold");
  if (p.release_threshold > p.contact_threshold) {
    throw ConfigError("contact.release_threshold: must not exceed contact.contact_threshold");
  }
  p.collision_ticks = static_cast<int>(std::lround(values.scalar("collision_window") * rate_hz));
  return p;
}

ContactState ContactClassifier::step(const Params& p, State& s, const Vec3& force,
                                     const AxisFlags& saturated) noexcept {
  const double f = force.norm();
  if (s.in_contact ? f < p.release_threshold : !(f > p.contact_threshold)) {
    s.in_contact = false;
    s.ticks_in_contact = 0;
    return ContactState::kNoContact;
  }
  s.in_contact = true;
  if (s.ticks_in_contact < p.collision_ticks) ++s.ticks_in_contact;
  if (saturated[0] || saturated[1] || saturated[2]) return ContactState::kSaturation;
  return s.ticks_in_contact < p.collision_ticks ? ContactState::kCollision
                                                : ContactState::kPenetration;
}

}  // namespace teleop
