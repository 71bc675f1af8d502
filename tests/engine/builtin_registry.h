#pragma once
/// \file A BlockRegistry filled from the plugins' Qt-free libraries linked into the test, plus
/// a scripted test device: engine tests run the real blocks without loading Qt plugins.
#include <functional>

#include "teleop/engine/registry.h"

namespace teleop::test {

/// Stylus position as a function of time (device frame), used by the "scripted" device.
using StylusScript = std::function<Vec3(double t)>;

/// Registry with replay, ideal_point, admittance, measured_cosh, virtual_spring_damper, none,
/// and a device "scripted" that follows `script` (engaged from t = 0, identity orientation).
BlockRegistry builtin_registry(StylusScript script = nullptr);

}  // namespace teleop::test
