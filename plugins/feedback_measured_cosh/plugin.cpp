// Thin Qt plugin: forwards to the Qt-free teleop_feedback_measured_cosh library.
#include "teleop/sdk/plugin.h"

#include <QObject>

#include "teleop/measured_cosh/measured_cosh.h"

namespace teleop::measured_cosh {

/// The "measured_cosh" FeedbackPlugin (metadata generated from block_info()).
class MeasuredCoshPlugin : public QObject, public teleop::sdk::FeedbackPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID TELEOP_FEEDBACK_PLUGIN_IID FILE "feedback_measured_cosh.json")
  Q_INTERFACES(teleop::sdk::FeedbackPlugin)

 public:
  /// Validates `values` and builds the feedback (throws ConfigError).
  std::unique_ptr<teleop::Feedback> create(const ParamValues& values,
                                           const BlockContext& ctx) const override {
    return make_feedback(values, ctx);
  }
};

}  // namespace teleop::measured_cosh

#include "plugin.moc"
