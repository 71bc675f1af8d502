// Thin Qt plugin: forwards to the Qt-free teleop_feedback_direct library.
#include "teleop/sdk/plugin.h"

#include <QObject>

#include "teleop/direct_feedback/direct_feedback.h"

namespace teleop::direct_feedback {

/// The "direct" FeedbackPlugin (metadata generated from block_info()).
class DirectFeedbackPlugin : public QObject, public teleop::sdk::FeedbackPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID TELEOP_FEEDBACK_PLUGIN_IID FILE "feedback_direct.json")
  Q_INTERFACES(teleop::sdk::FeedbackPlugin)

 public:
  /// Validates `values` and builds the feedback (throws ConfigError).
  std::unique_ptr<teleop::Feedback> create(const ParamValues& values,
                                           const BlockContext& ctx) const override {
    return make_feedback(values, ctx);
  }
};

}  // namespace teleop::direct_feedback

#include "plugin.moc"
