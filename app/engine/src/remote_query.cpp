#include "teleop/engine/remote_query.h"

namespace teleop {
namespace {

bool vec3_value(const ParamValues& values, const std::string& key, Vec3* out) {
  if (key.empty() || !values.contains(key)) return false;
  const auto& n = values.get(key).numbers;
  if (n.size() != 3) return false;
  *out = Vec3(n[0], n[1], n[2]);
  return true;
}

}  // namespace

const BlockRegistry::Entry* remote_entry(const Scenario& sc, const BlockRegistry& registry) {
  return registry.find(BlockKind::kRemote, sc.remote.plugin);
}

std::optional<SurfacePlane> remote_surface(const Scenario& sc, const BlockRegistry& registry) {
  const BlockRegistry::Entry* e = remote_entry(sc, registry);
  if (e == nullptr) return std::nullopt;
  SurfacePlane s;
  if (!vec3_value(sc.remote.values, capability_of(e->info, capability::kSurfaceNormal),
                  &s.normal) ||
      s.normal.norm() < 1e-9) {
    return std::nullopt;
  }
  s.normal.normalize();
  vec3_value(sc.remote.values, capability_of(e->info, capability::kSurfacePoint), &s.point);
  return s;
}

std::optional<std::string> remote_robot_description(const Scenario& sc,
                                                    const BlockRegistry& registry) {
  const BlockRegistry::Entry* e = remote_entry(sc, registry);
  if (e == nullptr) return std::nullopt;
  const std::string key = capability_of(e->info, capability::kRobotDescription);
  if (key.empty()) return std::nullopt;
  return sc.remote.values.contains(key) ? sc.remote.values.get(key).text : std::string();
}

bool remote_is_simulated(const Scenario& sc, const BlockRegistry& registry) {
  const BlockRegistry::Entry* e = remote_entry(sc, registry);
  return e != nullptr && capability_of(e->info, capability::kSimulated) == "true";
}

}  // namespace teleop
