// Thin Qt plugin: forwards to the Qt-free teleop_estimated_bound library.
#include "teleop/sdk/plugin.h"

#include <QObject>

#include "teleop/estimated_bound/controller.h"

namespace teleop::estimated_bound {

/// The "estimated_bound" ControllerPlugin (metadata generated from block_info()).
class EstimatedBoundPlugin : public QObject, public teleop::sdk::ControllerPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID TELEOP_CONTROLLER_PLUGIN_IID FILE "controller_estimated_bound.json")
  Q_INTERFACES(teleop::sdk::ControllerPlugin)

 public:
  /// Validates `values` and builds the controller (throws ConfigError).
  std::unique_ptr<teleop::Controller> create(const ParamValues& values,
                                             const BlockContext& ctx) const override {
    return make_controller(values, ctx);
  }
};

}  // namespace teleop::estimated_bound

#include "plugin.moc"
