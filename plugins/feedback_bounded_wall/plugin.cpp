// Thin Qt plugin: forwards to the Qt-free teleop_feedback_bounded_wall library.
#include "teleop/sdk/plugin.h"

#include <QObject>

#include "teleop/bounded_wall/bounded_wall.h"

namespace teleop::bounded_wall {

/// The "bounded_wall" FeedbackPlugin (metadata generated from block_info()).
class BoundedWallPlugin : public QObject, public teleop::sdk::FeedbackPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID TELEOP_FEEDBACK_PLUGIN_IID FILE "feedback_bounded_wall.json")
  Q_INTERFACES(teleop::sdk::FeedbackPlugin)

 public:
  /// Validates `values` and builds the feedback (throws ConfigError).
  std::unique_ptr<teleop::Feedback> create(const ParamValues& values,
                                           const BlockContext& ctx) const override {
    return make_feedback(values, ctx);
  }
};

}  // namespace teleop::bounded_wall

#include "plugin.moc"
