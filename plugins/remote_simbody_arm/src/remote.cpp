#include <memory>

#include "teleop/remote_simbody_arm/remote_simbody_arm.h"

namespace teleop::remote_simbody_arm {
namespace {

/// Remote adapter: all state lives in the preallocated ArmScene.
class SimbodyArmRemote final : public Remote {
 public:
  explicit SimbodyArmRemote(const sim::SceneConfig& cfg) : scene_(cfg) {}
  void initial_state(RemoteState& out) const noexcept override { scene_.initial_state(out); }
  void step(const RemoteCommand& cmd, RemoteState& out) noexcept override { scene_.step(cmd, out); }

 private:
  sim::ArmScene scene_;
};

}  // namespace

std::unique_ptr<Remote> create(const ParamValues& values, const BlockContext& ctx) {
  return std::make_unique<SimbodyArmRemote>(scene_config(values, ctx));
}

}  // namespace teleop::remote_simbody_arm
