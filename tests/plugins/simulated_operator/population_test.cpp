// The population of operators (population.h) and the operator's perception: the triangular
// draw, pinning, independent trait streams, the reported traits; vision (a stroke starts once
// the tool is seen touching, a lift ends once it is seen off) and the grip on a vibrating stylus.
#include "teleop/operator/population.h"

#include <gtest/gtest.h>

#include <cmath>

#include "teleop/operator/hand_operator.h"
#include "teleop/operator/simulated_operator.h"

namespace teleop::op {
namespace {

ParamValues defaults() { return ParamValues::defaults(block_info().params); }

TEST(Triangular, InverseCdfHitsTheEndsAndTheMode) {
  EXPECT_DOUBLE_EQ(triangular(1, 2, 4, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(triangular(1, 2, 4, 1.0), 4.0);
  EXPECT_NEAR(triangular(1, 2, 4, 1.0 / 3.0), 2.0, 1e-12);  // F(mode) = (2 - 1) / (4 - 1)
  EXPECT_DOUBLE_EQ(triangular(3, 3, 3, 0.7), 3.0);          // pinned
}

// Over many operators each trait's sample mean approaches (low + likely + high) / 3, and
// every draw stays inside [low, high].
TEST(Population, DrawsFollowTheThreePointEstimates) {
  const OperatorParams p = parse_operator_params(defaults());
  const auto& table = trait_table();
  std::vector<double> sum(table.size(), 0.0);
  const int n = 20000;
  for (int s = 1; s <= n; ++s) {
    const TrialDraw d = draw_trial(p, static_cast<std::uint64_t>(s));
    for (std::size_t i = 0; i < table.size(); ++i) {
      const double x = d.*(table[i].field);
      ASSERT_GE(x, table[i].low) << table[i].name;
      ASSERT_LE(x, table[i].high) << table[i].name;
      sum[i] += x;
    }
  }
  for (std::size_t i = 0; i < table.size(); ++i) {
    const TraitSpec& t = table[i];
    const double mean = (t.low + t.likely + t.high) / 3.0;
    EXPECT_NEAR(sum[i] / n, mean, 0.02 * (t.high - t.low)) << t.name;
  }
}

TEST(Population, PinningATraitLeavesTheOthersAlone) {
  ParamValues v = defaults();
  const TrialDraw a = draw_trial(parse_operator_params(v), 7);
  v.set_vec3("population.delay", Vec3::Constant(0.18));
  const TrialDraw b = draw_trial(parse_operator_params(v), 7);
  EXPECT_EQ(b.delay, 0.18);
  EXPECT_EQ(a.target_force, b.target_force);  // own streams: nothing else moved
  EXPECT_EQ(a.speed, b.speed);
  EXPECT_EQ(a.grip_stiffening, b.grip_stiffening);
  EXPECT_NE(draw_trial(parse_operator_params(v), 8).target_force, a.target_force);
}

TEST(Population, TheDeviceReportsItsOperator) {
  BlockContext ctx;
  ctx.seed = 3;
  const auto dev = create_device(defaults(), ctx);
  const std::vector<DeviceTrait> t = dev->traits();
  ASSERT_EQ(t.size(), trait_table().size() + 1);
  const TrialDraw d = draw_trial(parse_operator_params(defaults()), 3);
  EXPECT_EQ(t.front().name, "target_force");
  EXPECT_EQ(t.front().value, d.target_force);
  EXPECT_EQ(t.back().name, "target_force_device");
  EXPECT_DOUBLE_EQ(t.back().value, d.target_force * d.device_force_ratio);
}

TEST(Population, ReversedOrOutOfRangeEstimatesAreRefusedNamingTheKey) {
  ParamValues v = defaults();
  v.set_vec3("population.speed", Vec3(0.07, 0.06, 0.05));
  try {
    parse_operator_params(v);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("population.speed"), std::string::npos);
  }
  v = defaults();
  v.set_vec3("population.target_force", Vec3(5, 9, 40));  // above the weakest push
  EXPECT_THROW(parse_operator_params(v), ConfigError);
}

// A hand pressing one stroke onto a soft virtual surface (K = 25 N/m, felt 25 N/m * depth) that
// the operator also watches, as in scenario B: the feedback there fades long before the tool
// leaves the board.
struct Rig {
  OperatorParams p;
  TrialDraw d;
  std::unique_ptr<HandOperator> hand;
  explicit Rig(bool vision) {
    ParamValues v = defaults();
    v.set_flag("perception.vision", vision);
    p = parse_operator_params(v);
    d = draw_trial(p, 1);
    d.delay = 0.2;
    d.vision_delay = 0.05;
    hand = std::make_unique<HandOperator>(p, d, layout_hershey_text("I", "futural", 0.03), 0.0, 1.5,
                                          1e-3);
  }
};

TEST(Vision, AStrokeStartsOnceTheToolIsSeenTouching) {
  for (const bool vision : {false, true}) {
    Rig r(vision);
    const double surface = r.p.writing.start.z() - 0.004;
    int dwell_at = -1;
    for (int k = 0; k < 5000 && dwell_at < 0; ++k) {
      const double depth = surface - r.hand->position().z();
      r.hand->step(Vec3(0, 0, depth > 0 ? 25.0 * depth : 0.0));  // soft: 0.5 N needs 20 mm
      r.hand->see(depth > 0.0, -depth);
      if (r.hand->phase() == Phase::kDwell) dwell_at = k;
    }
    ASSERT_GT(dwell_at, 0);
    const double depth = surface - r.hand->position().z();
    if (vision) {
      EXPECT_LT(depth, 0.01) << "seen contact starts the stroke early";
    } else {
      EXPECT_GT(depth, 0.015) << "only the felt 0.5 N does";
    }
  }
}

TEST(Vision, ALiftEndsOnlyOnceTheToolIsSeenOffTheSurface) {
  Rig r(true);
  // Run to the lift of the only stroke with the tool always seen on the board and nothing felt.
  for (int k = 0; k < 20000 && r.hand->phase() != Phase::kLift; ++k) {
    r.hand->step(Vec3::Zero());
    r.hand->see(r.hand->phase() != Phase::kSettle && r.hand->phase() != Phase::kTravel, 0.0);
  }
  ASSERT_EQ(r.hand->phase(), Phase::kLift);
  for (int k = 0; k < 1000; ++k) {  // 1 s of lifting while the chalk is still seen touching
    r.hand->step(Vec3::Zero());
    r.hand->see(true, 0.0);
  }
  EXPECT_EQ(r.hand->phase(), Phase::kLift);
  for (int k = 0; k < 2000 && r.hand->phase() == Phase::kLift; ++k) {
    r.hand->step(Vec3::Zero());
    r.hand->see(false, 0.005);
  }
  EXPECT_NE(r.hand->phase(), Phase::kLift);
}

TEST(Grip, AVibratingStylusStiffensTheGripAStepDoesNot) {
  ParamValues v = defaults();
  v.set_vec3("population.grip_stiffening", Vec3::Constant(2.5));
  const OperatorParams p = parse_operator_params(v);
  const TrialDraw d = draw_trial(p, 1);
  HandOperator a(p, d, layout_hershey_text("I", "futural", 0.03), 0.0, 1.5, 1e-3);
  HandOperator b(p, d, layout_hershey_text("I", "futural", 0.03), 0.0, 1.5, 1e-3);
  for (int k = 0; k < 5000; ++k) {
    const double t = k * 1e-3;
    a.step(Vec3(0, 0, 1.5 + 1.5 * std::sin(2 * M_PI * 10 * t)));  // 10 Hz, 3 N swings
    b.step(Vec3(0, 0, t > 0.5 ? 3.0 : 0.0));                      // one touchdown step
  }
  EXPECT_GT(a.felt_vibration(), 19.0);  // two reversals per cycle, averaged over 1 s
  EXPECT_GT(a.grip_factor(), 2.4);      // close to the full 2.5 (20 reversals/s)
  EXPECT_LT(b.felt_vibration(), 1.0);
  EXPECT_DOUBLE_EQ(b.grip_factor(), 1.0);
}

}  // namespace
}  // namespace teleop::op
