#include <stdexcept>
#include <string>

#include "teleop/core/enum_names.h"
#include "teleop/core/param.h"
#include "teleop/core/plugin_info.h"
#include "teleop/core/types.h"

namespace teleop {

namespace {

constexpr EnumName<ContactState> kContactStates[] = {
    {ContactState::kNoContact, "no_contact"},
    {ContactState::kCollision, "collision"},
    {ContactState::kPenetration, "penetration"},
    {ContactState::kSaturation, "saturation"},
};

constexpr EnumName<ParamType> kParamTypes[] = {
    {ParamType::kScalar, "scalar"}, {ParamType::kInt, "int"},   {ParamType::kBool, "bool"},
    {ParamType::kVec3, "vec3"},     {ParamType::kMat3, "mat3"}, {ParamType::kString, "string"},
    {ParamType::kPath, "path"},
};

constexpr EnumName<BlockKind> kBlockKinds[] = {
    {BlockKind::kDevice, "device"},       {BlockKind::kController, "controller"},
    {BlockKind::kFeedback, "feedback"},   {BlockKind::kRemote, "remote"},
    {BlockKind::kTransport, "transport"},
};

}  // namespace

const char* to_string(ContactState s) noexcept { return name_of(kContactStates, s); }

const char* to_string(ParamType t) noexcept { return name_of(kParamTypes, t); }

ParamType param_type_from_string(const std::string& name) {
  if (const auto t = value_of(kParamTypes, name)) return *t;
  throw std::invalid_argument("unknown parameter type '" + name + "'");
}

const char* to_string(BlockKind k) noexcept { return name_of(kBlockKinds, k); }

BlockKind block_kind_from_string(const std::string& s) {
  if (const auto k = value_of(kBlockKinds, s)) return *k;
  throw std::invalid_argument("unknown block kind '" + s + "'");
}

std::string capability_of(const BlockInfo& info, std::string_view key) {
  const auto it = info.capabilities.find(std::string(key));
  return it == info.capabilities.end() ? std::string() : it->second;
}

}  // namespace teleop
