// The four plugin modules load, declare the expected IID and metadata, and create their blocks.
#include <gtest/gtest.h>

#include <QJsonObject>
#include <QPluginLoader>

#include "teleop/sdk/metadata.h"
#include "teleop/sdk/plugin.h"

namespace {

struct Expected {
  const char* file;
  const char* id;
  teleop::BlockKind kind;
};

const Expected kPlugins[] = {
    {PLUGIN_CONTROLLER_ADMITTANCE, "admittance", teleop::BlockKind::kController},
    {PLUGIN_FEEDBACK_MEASURED_COSH, "measured_cosh", teleop::BlockKind::kFeedback},
    {PLUGIN_FEEDBACK_VIRTUAL_SPRING_DAMPER, "virtual_spring_damper", teleop::BlockKind::kFeedback},
    {PLUGIN_FEEDBACK_NONE, "none", teleop::BlockKind::kFeedback},
};

TEST(ControlPlugins, MetadataIidAndFactories) {
  for (const Expected& e : kPlugins) {
    QPluginLoader loader(QString::fromUtf8(e.file));
    const QJsonObject meta = loader.metaData();
    ASSERT_FALSE(meta.isEmpty()) << e.file;
    EXPECT_EQ(meta.value("IID").toString(), teleop::sdk::expected_iid(e.kind)) << e.file;
    int api = 0;
    const teleop::BlockInfo info =
        teleop::sdk::block_info_from_json(meta.value("MetaData").toObject(), &api);
    EXPECT_EQ(info.id, e.id);
    EXPECT_EQ(info.kind, e.kind);
    EXPECT_EQ(api, teleop::kBlockApiVersion);
    QObject* obj = loader.instance();
    ASSERT_NE(obj, nullptr) << loader.errorString().toStdString();
    if (e.kind == teleop::BlockKind::kController) {
      auto* p = qobject_cast<teleop::sdk::ControllerPlugin*>(obj);
      ASSERT_NE(p, nullptr);
      EXPECT_NE(p->create(teleop::ParamValues{}, teleop::BlockContext{}), nullptr);
    } else {
      auto* p = qobject_cast<teleop::sdk::FeedbackPlugin*>(obj);
      ASSERT_NE(p, nullptr);
      EXPECT_NE(p->create(teleop::ParamValues{}, teleop::BlockContext{}), nullptr);
    }
  }
}

}  // namespace
