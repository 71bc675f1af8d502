#pragma once
/// \file What a front end may ask about a scenario's remote without knowing its plugin id: the
/// answers come from the capability keys of the remote's BlockInfo (teleop::capability).
#include <optional>
#include <string>

#include "teleop/core/types.h"
#include "teleop/engine/registry.h"
#include "teleop/engine/scenario.h"

namespace teleop {

/// A planar contact surface of the remote scene, robot base frame.
struct SurfacePlane {
  Vec3 point = Vec3::Zero();    ///< a point on the surface
  Vec3 normal = Vec3::UnitZ();  ///< outward unit normal
};

/// The entry of the scenario's remote plugin, or nullptr when it is not registered.
const BlockRegistry::Entry* remote_entry(const Scenario& sc, const BlockRegistry& registry);

/// The contact surface the remote declares (capabilities surface.point / surface.normal, read
/// from the scenario's remote section), or nothing when the remote has no such surface.
std::optional<SurfacePlane> remote_surface(const Scenario& sc, const BlockRegistry& registry);

/// The robot description (URDF path, as written in the scenario; empty when the scenario leaves
/// the remote's default) when the remote has a robot (capability robot_description), else nothing.
std::optional<std::string> remote_robot_description(const Scenario& sc,
                                                    const BlockRegistry& registry);

/// True when the remote declares itself simulated (capability simulated).
bool remote_is_simulated(const Scenario& sc, const BlockRegistry& registry);

}  // namespace teleop
