#include "teleop/sim/resources.h"

#include <cstdlib>

namespace teleop::sim {

std::string resources_dir() {
  if (const char* env = std::getenv("TELEOP_RESOURCES_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return TELEOP_SOURCE_RESOURCES_DIR;
}

std::string default_urdf_path() { return resources_dir() + "/robots/ur5e.urdf"; }

}  // namespace teleop::sim
