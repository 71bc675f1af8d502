#pragma once
/// \file A BlockRegistry filled from the plugins' Qt-free libraries linked into the test, plus
/// a scripted test device: engine tests run the real blocks without loading Qt plugins.
#include <functional>

#include "teleop/engine/registry.h"

namespace teleop::test {

/// Stylus position as a function of time (device frame), used by the "scripted" device.
using StylusScript = std::function<Vec3(double t)>;

/// Registry with replay, ideal_point, admittance, measured_cosh, virtual_spring_damper, none,
/// and a device "scripted" that follows `script` (engaged from t = 0, identity orientation). The
/// scripted device reports one trait, {"reach", 0.5}, and counts what it is shown.
BlockRegistry builtin_registry(StylusScript script = nullptr);

/// What the scripted devices were shown (Device::observe) since the last reset.
struct ObservedScene {
  long views = 0;           ///< observe() calls
  long touching = 0;        ///< of which with the tool in contact
  double lowest_tip = 1e9;  ///< smallest tip height above the surface seen (m)
};
ObservedScene& scripted_observations();

}  // namespace teleop::test
