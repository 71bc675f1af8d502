// Thin Qt plugin: forwards to the Qt-free teleop_admittance library.
#include "teleop/sdk/plugin.h"

#include <QObject>

#include "teleop/admittance/controller.h"

namespace teleop::admittance {

/// The "admittance" ControllerPlugin (metadata generated from block_info()).
class AdmittancePlugin : public QObject, public teleop::sdk::ControllerPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID TELEOP_CONTROLLER_PLUGIN_IID FILE "controller_admittance.json")
  Q_INTERFACES(teleop::sdk::ControllerPlugin)

 public:
  /// Validates `values` and builds the controller (throws ConfigError).
  std::unique_ptr<teleop::Controller> create(const ParamValues& values,
                                             const BlockContext& ctx) const override {
    return make_controller(values, ctx);
  }
};

}  // namespace teleop::admittance

#include "plugin.moc"
