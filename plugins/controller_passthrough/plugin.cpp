// Thin Qt plugin: forwards to the Qt-free teleop_passthrough library.
#include "teleop/sdk/plugin.h"

#include <QObject>

#include "teleop/passthrough/passthrough.h"

namespace teleop::passthrough {

/// The "passthrough" ControllerPlugin (metadata generated from block_info()).
class PassthroughPlugin : public QObject, public teleop::sdk::ControllerPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID TELEOP_CONTROLLER_PLUGIN_IID FILE "controller_passthrough.json")
  Q_INTERFACES(teleop::sdk::ControllerPlugin)

 public:
  /// Validates `values` and builds the controller (throws ConfigError).
  std::unique_ptr<teleop::Controller> create(const ParamValues& values,
                                             const BlockContext& ctx) const override {
    return make_controller(values, ctx);
  }
};

}  // namespace teleop::passthrough

#include "plugin.moc"
