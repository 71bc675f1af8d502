// Enum name tables (enum_names.h): every name written is read back to the same value.
#include "teleop/core/enum_names.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "teleop/core/passivity.h"
#include "teleop/core/plugin_info.h"
#include "teleop/core/teleop_modes.h"
#include "teleop/core/types.h"

namespace teleop {
namespace {

enum class Colour { kRed, kGreen, kBlue };
constexpr EnumName<Colour> kColours[] = {{Colour::kRed, "red"}, {Colour::kGreen, "green"}};

TEST(EnumNames, NamesAndValuesRoundTripAndUnknownsAreReported) {
  static_assert(name_of(kColours, Colour::kGreen)[0] == 'g');  // usable at compile time
  EXPECT_STREQ(name_of(kColours, Colour::kRed), "red");
  EXPECT_STREQ(name_of(kColours, Colour::kBlue), "?");  // not in the table
  EXPECT_EQ(value_of(kColours, "green"), Colour::kGreen);
  EXPECT_FALSE(value_of(kColours, "Green").has_value());  // names are exact
  EXPECT_FALSE(value_of(kColours, "").has_value());
}

TEST(EnumNames, EveryBlockKindAndParamTypeParsesBackFromItsName) {
  for (BlockKind k : {BlockKind::kDevice, BlockKind::kController, BlockKind::kFeedback,
                      BlockKind::kRemote, BlockKind::kTransport}) {
    EXPECT_EQ(block_kind_from_string(to_string(k)), k) << to_string(k);
  }
  EXPECT_THROW(block_kind_from_string("gripper"), std::invalid_argument);
  for (ParamType t : {ParamType::kScalar, ParamType::kInt, ParamType::kBool, ParamType::kVec3,
                      ParamType::kMat3, ParamType::kString, ParamType::kPath}) {
    EXPECT_EQ(param_type_from_string(to_string(t)), t) << to_string(t);
  }
  EXPECT_THROW(param_type_from_string("quaternion"), std::invalid_argument);
}

TEST(EnumNames, TheLoggedNamesStayTheSame) {  // they are columns and event names in old logs
  EXPECT_STREQ(to_string(ContactState::kNoContact), "no_contact");
  EXPECT_STREQ(to_string(ContactState::kSaturation), "saturation");
  EXPECT_STREQ(to_string(TeleopPhase::kAligning), "aligning");
  EXPECT_STREQ(Passivity::to_string(Passivity::Mode::kPoPc), "po_pc");
  EXPECT_STREQ(to_string(BlockKind::kTransport), "transport");
}

}  // namespace
}  // namespace teleop
