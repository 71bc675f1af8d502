// Real-time rule: step() of every block in this folder performs no heap allocation.
#include <gtest/gtest.h>

#include "alloc_guard.h"
#include "press_loop.h"
#include "teleop/measured_cosh/measured_cosh.h"
#include "teleop/no_feedback/no_feedback.h"
#include "teleop/virtual_spring_damper/virtual_spring_damper.h"
#include "test_util.h"

namespace teleop::test {
namespace {

TEST(AllocGuard, CountsAllocations) {
  AllocGuard guard;
  auto* v = new std::vector<int>(64);
  asm volatile("" : : "g"(v) : "memory");  // keep the allocation observable
  delete v;
  EXPECT_GE(guard.count(), 2u);
}

TEST(AllocGuard, ControllerStepAndResetDoNotAllocate) {
  Wall wall;
  wall.tool_mass = 0.3;
  ParamValues v = admittance_values(true);
  v.set_scalar("tool.mass", 0.3);
  auto ctrl = admittance::make_controller(v, BlockContext{});
  EXPECT_EQ(press_loop_allocations(*ctrl, wall, Vec3(0.3, 0.0, 0.01), tool_down(), 6000), 0u);
}

TEST(AllocGuard, FeedbackStepsDoNotAllocate) {
  ParamValues keep;
  keep.set_text("offset", "keep");
  std::unique_ptr<Feedback> blocks[] = {
      measured_cosh::make_feedback(ParamValues{}, BlockContext{}),
      measured_cosh::make_feedback(keep, BlockContext{}),
      virtual_spring_damper::make_feedback(ParamValues{}, BlockContext{}),
      no_feedback::make_feedback(ParamValues{}, BlockContext{})};
  FeedbackInputs in;
  in.q_e = tool_down();
  FeedbackOutputs out;
  std::size_t count = 0;
  {
    AllocGuard guard;
    for (auto& fb : blocks) {
      fb->reset();
      for (int i = 0; i < 1000; ++i) {
        in.force_ee = Vec3(0.01 * i, -0.02 * i, 0.03 * i);
        in.p_h = Vec3(0.0, 0.0, -1e-4 * i);
        fb->step(in, out);
      }
    }
    count = guard.count();
  }
  EXPECT_EQ(count, 0u);
}

}  // namespace
}  // namespace teleop::test
