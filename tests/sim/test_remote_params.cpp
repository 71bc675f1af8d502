// The block's parameter table, validation and the Remote factory.
#include <gtest/gtest.h>

#include <set>

#include "sim_test_util.h"

namespace teleop::remote_simbody_arm {
namespace {

void expect_config_error(ParamValues v, const std::string& key) {
  try {
    (void)sim::test::default_config(v);
    FAIL() << "no error for " << key;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

TEST(RemoteParams, TableIsComplete) {
  const BlockInfo info = block_info();
  EXPECT_EQ(info.id, "simbody_arm");
  EXPECT_EQ(info.kind, BlockKind::kRemote);
  std::set<std::string> names;
  for (const ParamSpec& p : info.params) {
    EXPECT_TRUE(names.insert(p.name).second) << p.name;
    EXPECT_FALSE(p.description.empty()) << p.name;
    EXPECT_EQ(check_value(p, ParamValues::defaults(info.params).get(p.name)), "") << p.name;
  }
}

TEST(RemoteParams, InvalidValuesNameTheirKey) {
  ParamValues v = sim::test::default_values();
  v.set_vec3("board.normal", Vec3::Zero());
  expect_config_error(v, "board.normal");

  v = sim::test::default_values();
  v.set_text("urdf", "/does/not/exist.urdf", ParamType::kPath);
  expect_config_error(v, "urdf");

  v = sim::test::default_values();
  v.set_scalar("sensor.rate_hz", 2000);
  expect_config_error(v, "sensor.rate_hz");

  v = sim::test::default_values();
  v.set_vec3("board.point", Vec3(0.3, 0, 0.45));  // tip would start behind the surface
  expect_config_error(v, "board.point");

  v = sim::test::default_values();
  v.set_vec3("initial_joint_positions.q1_q3", Vec3(0, -1.57, 4.0));  // elbow limit is pi
  expect_config_error(v, "initial_joint_positions.q1_q3");

  v = sim::test::default_values();
  v.set_scalar("board.stiffness", -5);
  expect_config_error(v, "board.stiffness");
}

TEST(RemoteParams, FactoryBuildsAWorkingRemote) {
  BlockContext ctx;
  ctx.seed = 3;
  const auto remote = create(sim::test::default_values(), ctx);
  RemoteState s0, s;
  remote->initial_state(s0);
  EXPECT_NEAR(s0.ee.p.x(), 0.5669, 1e-3);  // default start: tool horizontal, 2.3 cm off board
  RemoteCommand cmd;
  cmd.pose = s0.ee;
  for (int k = 0; k < 10; ++k) remote->step(cmd, s);
  EXPECT_TRUE(s.ee.p.allFinite());
}

}  // namespace
}  // namespace teleop::remote_simbody_arm
