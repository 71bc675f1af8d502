// Thin Qt plugin: forwards to the Qt-free teleop_feedback_none library.
#include "teleop/sdk/plugin.h"

#include <QObject>

#include "teleop/no_feedback/no_feedback.h"

namespace teleop::no_feedback {

/// The "none" FeedbackPlugin (metadata generated from block_info()).
class NoFeedbackPlugin : public QObject, public teleop::sdk::FeedbackPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID TELEOP_FEEDBACK_PLUGIN_IID FILE "feedback_none.json")
  Q_INTERFACES(teleop::sdk::FeedbackPlugin)

 public:
  /// Validates `values` and builds the feedback (throws ConfigError).
  std::unique_ptr<teleop::Feedback> create(const ParamValues& values,
                                           const BlockContext& ctx) const override {
    return make_feedback(values, ctx);
  }
};

}  // namespace teleop::no_feedback

#include "plugin.moc"
