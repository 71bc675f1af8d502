// Thin Qt plugin: forwards to the Qt-free teleop_openhaptics library.
#include "teleop/sdk/plugin.h"

#include <QObject>

#include "teleop/openhaptics/openhaptics_device.h"

namespace teleop::openhaptics {

/// Qt plugin exposing the `openhaptics` device.
class OpenHapticsPlugin : public QObject, public sdk::DevicePlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID TELEOP_DEVICE_PLUGIN_IID FILE "device_openhaptics.json")
  Q_INTERFACES(teleop::sdk::DevicePlugin)

 public:
  std::unique_ptr<Device> create(const ParamValues& values,
                                 const BlockContext& ctx) const override {
    return create_device(values, ctx);
  }
};

}  // namespace teleop::openhaptics

#include "plugin.moc"
