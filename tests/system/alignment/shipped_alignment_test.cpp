// The shipped simulated scenarios turn the alignment gate on with a registered tool_rotation
// (issue #22): the operator's first engage is aligned, following starts on that very tick, and
// the run is the gate-off run to the bit but for the `aligned` event.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "freehand_registry.h"
#include "session_run.h"
#include "teleop/bounded_wall/bounded_wall.h"
#include "teleop/engine/session.h"
#include "teleop/estimated_bound/controller.h"
#include "teleop/remote_simbody_arm/remote_simbody_arm.h"

namespace teleop {
namespace {

BlockRegistry registry() {
  BlockRegistry reg = test::freehand_registry();
  reg.add(remote_simbody_arm::block_info(), RemoteFactoryFn(remote_simbody_arm::create));
  reg.add(estimated_bound::block_info(), ControllerFactoryFn(estimated_bound::make_controller));
  reg.add(bounded_wall::block_info(), FeedbackFactoryFn(bounded_wall::make_feedback));
  return reg;
}

std::vector<TickRecord> run(const BlockRegistry& reg, const std::string& name,
                            std::vector<std::string> sets) {
  sets.push_back("duration=1.5");
  const Scenario sc =
      load_scenario(TELEOP_SOURCE_DIR "/resources/scenarios/" + name + ".yaml", sets, reg);
  Session s(sc, reg);
  return test::tick_to_end(s);
}

class ShippedScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedScenario, StartsAlignedAndTheGateChangesOnlyTheEvent) {
  const BlockRegistry reg = registry();
  const Scenario sc = load_scenario(
      TELEOP_SOURCE_DIR "/resources/scenarios/" + std::string(GetParam()) + ".yaml", {}, reg);
  ASSERT_GT(sc.teleop.scalar("align_tolerance"), 0.0) << "the gate is on in " << GetParam();

  const auto gated = run(reg, GetParam(), {});
  const auto open = run(reg, GetParam(), {"teleop.align_tolerance=0"});
  ASSERT_EQ(gated.size(), open.size());
  int first_engaged = -1;
  for (size_t i = 0; i < gated.size(); ++i) {
    const TickRecord& g = gated[i];
    const TickRecord& o = open[i];
    for (V3 TickRecord::*m : {&TickRecord::p_h, &TickRecord::p_c, &TickRecord::p_ee,
                              &TickRecord::f_e, &TickRecord::f_h}) {
      ASSERT_EQ(std::memcmp((g.*m).data(), (o.*m).data(), sizeof(V3)), 0) << "tick " << i;
    }
    ASSERT_EQ(g.events & ~kEventAligned, o.events) << "tick " << i;
    ASSERT_NE(g.teleop_phase, static_cast<std::uint8_t>(TeleopPhase::kAligning)) << "tick " << i;
    if (first_engaged < 0 && (g.events & kEventEngaged)) {
      first_engaged = static_cast<int>(i);
      EXPECT_TRUE(g.events & kEventAligned) << "following starts on the engaging tick";
      EXPECT_EQ(g.teleop_phase, static_cast<std::uint8_t>(TeleopPhase::kFollowing));
      EXPECT_LT(g.align_error, 1e-6);
    }
  }
  EXPECT_GE(first_engaged, 0) << "the operator engages within 1.5 s";
}

INSTANTIATE_TEST_SUITE_P(Simulated, ShippedScenario,
                         ::testing::Values("A-measured-feedback", "B-virtual-feedback",
                                           "C-virtual-feedback-saturation", "D-estimated-bounded",
                                           "freehand", "simbody-wall-demo"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace teleop
