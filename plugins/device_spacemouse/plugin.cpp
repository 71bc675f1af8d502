// Thin Qt plugin: forwards to the Qt-free teleop_spacemouse library.
#include "teleop/sdk/plugin.h"

#include <QObject>

#include "teleop/spacemouse/spacemouse_device.h"

namespace teleop::spacemouse {

/// Qt plugin exposing the `spacemouse` device.
class SpaceMousePlugin : public QObject, public sdk::DevicePlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID TELEOP_DEVICE_PLUGIN_IID FILE "device_spacemouse.json")
  Q_INTERFACES(teleop::sdk::DevicePlugin)

 public:
  std::unique_ptr<Device> create(const ParamValues& values,
                                 const BlockContext& ctx) const override {
    return create_device(values, ctx);
  }
};

}  // namespace teleop::spacemouse

#include "plugin.moc"
