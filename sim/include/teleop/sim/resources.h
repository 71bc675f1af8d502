#pragma once
/// \file Locations of the bundled robot and meshes.
#include <string>

namespace teleop::sim {

/// The resources/ directory: $TELEOP_RESOURCES_DIR if set, else the source tree's resources/
/// (compile definition; an installed layout lookup belongs to the packaging issue).
std::string resources_dir();
/// resources_dir() + "/robots/ur5e.urdf", the arm used when the scenario gives no `urdf`.
std::string default_urdf_path();

}  // namespace teleop::sim
