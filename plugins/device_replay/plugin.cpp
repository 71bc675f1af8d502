// Thin Qt plugin around teleop_replay.
#include <QObject>

#include "teleop/replay/replay_device.h"
#include "teleop/sdk/plugin.h"

class ReplayDevicePlugin : public QObject, public teleop::sdk::DevicePlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID TELEOP_DEVICE_PLUGIN_IID FILE "device_replay.json")
  Q_INTERFACES(teleop::sdk::DevicePlugin)

 public:
  std::unique_ptr<teleop::Device> create(const teleop::ParamValues& values,
                                         const teleop::BlockContext& ctx) const override {
    return teleop::replay::make_device(values, ctx);
  }
};

#include "plugin.moc"
