#include "sim_test_util.h"

namespace teleop::sim::test {

ParamValues default_values() {
  return ParamValues::defaults(remote_simbody_arm::block_info().params);
}

SceneConfig default_config(const ParamValues& values, std::uint64_t seed) {
  BlockContext ctx;
  ctx.rate_hz = 1000;
  ctx.seed = seed;
  return remote_simbody_arm::scene_config(values, ctx);
}

Wrench compensate(const Wrench& w, const Quat& q_e, const ToolParams& tool, const Vec3& g) {
  const Vec3 fg = tool.mass * (q_e.toRotationMatrix().transpose() * g);
  Wrench out;
  out.force = w.force - fg;
  out.torque = w.torque - tool.com.cross(fg);
  return out;
}

}  // namespace teleop::sim::test
