#include "teleop/core/param.h"

#include <gtest/gtest.h>

namespace teleop {
namespace {

TEST(Params, CheckValueExplainsWhatWasExpected) {
  const ParamSpec s = vec3_param("stiffness", "N/m", Vec3(1, 1, 1), 0, 1e6, "");
  ParamValue v{ParamType::kVec3, {1, 2}, ""};
  EXPECT_NE(check_value(s, v).find("3 numbers"), std::string::npos);
  v.numbers = {1, 2, -3};
  EXPECT_NE(check_value(s, v).find("outside the range"), std::string::npos);
  v.numbers = {1, 2, 3};
  EXPECT_EQ(check_value(s, v), "");
}

TEST(Params, ChoicesSuggestTheClosestValue) {
  const ParamSpec s = string_param("offset", "rescale", {"rescale", "keep"}, "");
  const std::string msg = check_value(s, ParamValue{ParamType::kString, {}, "rescal"});
  EXPECT_NE(msg.find("did you mean 'rescale'"), std::string::npos) << msg;
}

TEST(Params, ClosestMatch) {
  EXPECT_EQ(closest_match("stifness", {"stiffness", "damping", "mass"}), "stiffness");
  EXPECT_EQ(closest_match("zzzzzz", {"stiffness", "damping", "mass"}), "");
}

TEST(Params, DefaultsAndTypedGetters) {
  const ParamTable t = {scalar_param("a", "", 2.5, 0, 10, ""), bool_param("b", true, ""),
                        mat3_param("m", "", Mat3::Identity(), -1, 1, "")};
  const ParamValues v = ParamValues::defaults(t);
  EXPECT_EQ(v.scalar("a"), 2.5);
  EXPECT_TRUE(v.flag("b"));
  EXPECT_TRUE(v.mat3("m").isIdentity());
  EXPECT_THROW(v.vec3("a"), ConfigError);
  EXPECT_THROW(v.scalar("missing"), ConfigError);
}

}  // namespace
}  // namespace teleop
