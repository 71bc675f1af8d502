// Thin Qt plugin: forwards to the Qt-free teleop_feedback_virtual_spring_damper library.
#include "teleop/sdk/plugin.h"

#include <QObject>

#include "teleop/virtual_spring_damper/virtual_spring_damper.h"

namespace teleop::virtual_spring_damper {

/// The "virtual_spring_damper" FeedbackPlugin (metadata generated from block_info()).
class VirtualSpringDamperPlugin : public QObject, public teleop::sdk::FeedbackPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID TELEOP_FEEDBACK_PLUGIN_IID FILE "feedback_virtual_spring_damper.json")
  Q_INTERFACES(teleop::sdk::FeedbackPlugin)

 public:
  /// Validates `values` and builds the feedback (throws ConfigError).
  std::unique_ptr<teleop::Feedback> create(const ParamValues& values,
                                           const BlockContext& ctx) const override {
    return make_feedback(values, ctx);
  }
};

}  // namespace teleop::virtual_spring_damper

#include "plugin.moc"
