// Thin Qt plugin: forwards to the Qt-free teleop_remote_simbody_arm library.
#include "teleop/sdk/plugin.h"

#include <QObject>

#include "teleop/remote_simbody_arm/remote_simbody_arm.h"

namespace teleop::remote_simbody_arm {

class SimbodyArmPlugin : public QObject, public sdk::RemotePlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID TELEOP_REMOTE_PLUGIN_IID FILE "remote_simbody_arm.json")
  Q_INTERFACES(teleop::sdk::RemotePlugin)

 public:
  std::unique_ptr<Remote> create(const ParamValues& values,
                                 const BlockContext& ctx) const override {
    return remote_simbody_arm::create(values, ctx);
  }
};

}  // namespace teleop::remote_simbody_arm

#include "plugin.moc"
