// The built plugin module loads with QPluginLoader, carries the generated metadata and creates
// a working device.
#include <gtest/gtest.h>

#include <QJsonObject>
#include <QPluginLoader>

#include "teleop/operator/simulated_operator.h"
#include "teleop/sdk/metadata.h"
#include "teleop/sdk/plugin.h"

namespace teleop::op {
namespace {

TEST(OperatorPlugin, LoadsAndCreatesTheDevice) {
  QPluginLoader loader(QStringLiteral(TELEOP_OPERATOR_PLUGIN_FILE));
  const QJsonObject meta = loader.metaData();
  ASSERT_EQ(meta.value("IID").toString(), QStringLiteral(TELEOP_DEVICE_PLUGIN_IID));
  int api = 0;
  const BlockInfo info = sdk::block_info_from_json(meta.value("MetaData").toObject(), &api);
  EXPECT_EQ(api, kBlockApiVersion);
  EXPECT_EQ(info.id, "simulated_operator");
  EXPECT_EQ(info.kind, BlockKind::kDevice);
  EXPECT_EQ(info.params.size(), block_info().params.size());

  QObject* instance = loader.instance();
  ASSERT_NE(instance, nullptr) << loader.errorString().toStdString();
  auto* plugin = qobject_cast<sdk::DevicePlugin*>(instance);
  ASSERT_NE(plugin, nullptr);
  std::unique_ptr<Device> dev = plugin->create(ParamValues::defaults(info.params), BlockContext{});
  ASSERT_NE(dev, nullptr);
  DeviceSample s;
  dev->read(0, s);
  EXPECT_TRUE(s.valid);
  EXPECT_DOUBLE_EQ(dev->force_limit(), 3.3);
  dev.reset();
  loader.unload();
}

}  // namespace
}  // namespace teleop::op
