#include <stdexcept>
#include <string>

#include "teleop/core/param.h"
#include "teleop/core/plugin_info.h"
#include "teleop/core/types.h"

namespace teleop {

const char* to_string(ContactState s) noexcept {
  switch (s) {
    case ContactState::kNoContact:
      return "no_contact";
    case ContactState::kCollision:
      return "collision";
    case ContactState::kPenetration:
      return "penetration";
    case ContactState::kSaturation:
      return "saturation";
  }
  return "?";
}

const char* to_string(ParamType t) noexcept {
  switch (t) {
    case ParamType::kScalar:
      return "scalar";
    case ParamType::kInt:
      return "int";
    case ParamType::kBool:
      return "bool";
    case ParamType::kVec3:
      return "vec3";
    case ParamType::kMat3:
      return "mat3";
    case ParamType::kString:
      return "string";
    case ParamType::kPath:
      return "path";
  }
  return "?";
}

ParamType param_type_from_string(const std::string& name) {
  for (ParamType t : {ParamType::kScalar, ParamType::kInt, ParamType::kBool, ParamType::kVec3,
                      ParamType::kMat3, ParamType::kString, ParamType::kPath}) {
    if (name == to_string(t)) return t;
  }
  throw std::invalid_argument("unknown parameter type '" + name + "'");
}

const char* to_string(BlockKind k) noexcept {
  switch (k) {
    case BlockKind::kDevice:
      return "device";
    case BlockKind::kController:
      return "controller";
    case BlockKind::kFeedback:
      return "feedback";
    case BlockKind::kRemote:
      return "remote";
  }
  return "?";
}

BlockKind block_kind_from_string(const std::string& s) {
  for (BlockKind k :
       {BlockKind::kDevice, BlockKind::kController, BlockKind::kFeedback, BlockKind::kRemote}) {
    if (s == to_string(k)) return k;
  }
  throw std::invalid_argument("unknown block kind '" + s + "'");
}

std::string capability_of(const BlockInfo& info, std::string_view key) {
  const auto it = info.capabilities.find(std::string(key));
  return it == info.capabilities.end() ? std::string() : it->second;
}

}  // namespace teleop
