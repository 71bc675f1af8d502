// Thin Qt plugin: forwards to the Qt-free teleop_operator library.
#include "teleop/sdk/plugin.h"

#include <QObject>

#include "teleop/operator/simulated_operator.h"

namespace teleop::op {

/// Qt plugin exposing the `simulated_operator` device.
class SimulatedOperatorPlugin : public QObject, public sdk::DevicePlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID TELEOP_DEVICE_PLUGIN_IID FILE "device_simulated_operator.json")
  Q_INTERFACES(teleop::sdk::DevicePlugin)

 public:
  std::unique_ptr<Device> create(const ParamValues& values,
                                 const BlockContext& ctx) const override {
    return create_device(values, ctx);
  }
};

}  // namespace teleop::op

#include "plugin.moc"
