// Thin Qt plugin: forwards to the Qt-free teleop_dhd library.
#include "teleop/sdk/plugin.h"

#include <QObject>

#include "teleop/dhd/dhd_device.h"

namespace teleop::dhd {

/// Qt plugin exposing the `dhd` device.
class DhdPlugin : public QObject, public sdk::DevicePlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID TELEOP_DEVICE_PLUGIN_IID FILE "device_dhd.json")
  Q_INTERFACES(teleop::sdk::DevicePlugin)

 public:
  std::unique_ptr<Device> create(const ParamValues& values,
                                 const BlockContext& ctx) const override {
    return create_device(values, ctx);
  }
};

}  // namespace teleop::dhd

#include "plugin.moc"
