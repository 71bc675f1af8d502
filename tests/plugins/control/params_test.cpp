// Block metadata and parameter validation: bad values raise ConfigError naming the key.
#include <gtest/gtest.h>

#include "error_text.h"
#include "teleop/measured_cosh/measured_cosh.h"
#include "teleop/no_feedback/no_feedback.h"
#include "teleop/virtual_spring_damper/virtual_spring_damper.h"
#include "test_util.h"

namespace teleop::test {
namespace {

template <class Fn>
std::string config_error(Fn fn) {
  return error_text<ConfigError>(fn, "<no ConfigError>");
}

std::string admittance_error(const ParamValues& v, BlockContext ctx = {}) {
  return config_error([&] { admittance::make_controller(v, ctx); });
}

TEST(BlockInfo, IdsKindsVersionsAndValidDefaults) {
  const BlockInfo infos[] = {admittance::block_info(), measured_cosh::block_info(),
                             virtual_spring_damper::block_info(), no_feedback::block_info()};
  const char* ids[] = {"admittance", "measured_cosh", "virtual_spring_damper", "none"};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(infos[i].id, ids[i]);
    EXPECT_EQ(infos[i].version, "1.0.0");
    EXPECT_EQ(infos[i].kind, i == 0 ? BlockKind::kController : BlockKind::kFeedback);
    EXPECT_FALSE(infos[i].description.empty());
    const ParamValues defaults = ParamValues::defaults(infos[i].params);
    for (const ParamSpec& s : infos[i].params) {
      EXPECT_FALSE(s.description.empty()) << s.name;
      EXPECT_EQ(check_value(s, defaults.get(s.name)), "") << s.name;
    }
  }
  std::vector<std::string> names;
  for (const ParamSpec& s : admittance::block_info().params) names.push_back(s.name);
  for (const char* key :
       {"mass", "damping", "stiffness", "desired_force", "tool.mass", "tool.com", "gravity",
        "saturation.enabled", "saturation.threshold", "saturation.env_stiffness"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), key), names.end()) << key;
  }
}

TEST(AdmittanceParams, InvalidValuesNameTheKey) {
  ParamValues v;
  v.set_vec3("mass", Vec3(2.0, -1.0, 2.0));
  EXPECT_NE(admittance_error(v).find("'mass'"), std::string::npos) << admittance_error(v);

  v = ParamValues{};
  v.set_vec3("stifness", Vec3::Constant(100.0));
  const std::string typo = admittance_error(v);
  EXPECT_NE(typo.find("'stifness'"), std::string::npos) << typo;
  EXPECT_NE(typo.find("'stiffness'"), std::string::npos) << typo;  // suggestion

  v = ParamValues{};
  v.set_scalar("saturation.threshold", 5.0);  // a scalar where a vec3 is expected
  EXPECT_NE(admittance_error(v).find("'saturation.threshold'"), std::string::npos);

  v = ParamValues{};
  v.set_vec3("saturation.env_stiffness", Vec3(1e4, 0.0, 1e4));
  EXPECT_NE(admittance_error(v).find("'saturation.env_stiffness'"), std::string::npos);

  v = ParamValues{};
  v.set_scalar("tool.mass", -0.1);
  EXPECT_NE(admittance_error(v).find("'tool.mass'"), std::string::npos);

  v = ParamValues{};
  v.set_vec3("stiffness", Vec3(500.0, 0.0, 500.0));
  EXPECT_NE(admittance_error(v).find("'stiffness'"), std::string::npos);
  v.set_flag("saturation.enabled", false);  // pure damping on y is fine without saturation
  EXPECT_NO_THROW(admittance::make_controller(v, BlockContext{}));

  BlockContext bad;
  bad.rate_hz = 0;
  EXPECT_NE(admittance_error(ParamValues{}, bad).find("rate_hz"), std::string::npos);
}

TEST(FeedbackParams, InvalidValuesNameTheKey) {
  ParamValues v;
  v.set_text("offset", "rescal");
  std::string msg = config_error([&] { measured_cosh::make_feedback(v, BlockContext{}); });
  EXPECT_NE(msg.find("'offset'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("rescale"), std::string::npos) << msg;

  v = ParamValues{};
  v.set_vec3("max_expected_force", Vec3(12.0, 0.0, 12.0));
  msg = config_error([&] { measured_cosh::make_feedback(v, BlockContext{}); });
  EXPECT_NE(msg.find("'max_expected_force'"), std::string::npos) << msg;

  v = ParamValues{};
  v.set_vec3("damping", Vec3(1.0, -1.0, 1.0));
  msg = config_error([&] { virtual_spring_damper::make_feedback(v, BlockContext{}); });
  EXPECT_NE(msg.find("'damping'"), std::string::npos) << msg;

  v = ParamValues{};
  v.set_scalar("device_force_limit", -3.0);
  msg = config_error([&] { virtual_spring_damper::make_feedback(v, BlockContext{}); });
  EXPECT_NE(msg.find("'device_force_limit'"), std::string::npos) << msg;

  v = ParamValues{};
  v.set_scalar("gain", 1.0);
  msg = config_error([&] { no_feedback::make_feedback(v, BlockContext{}); });
  EXPECT_NE(msg.find("'gain'"), std::string::npos) << msg;
}

}  // namespace
}  // namespace teleop::test
