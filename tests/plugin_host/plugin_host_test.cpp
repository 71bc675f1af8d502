#include "teleop/host/plugin_host.h"

#include <gtest/gtest.h>

#include <QDir>
#include <map>

#include "teleop/engine/scenario.h"
#include "teleop/engine/session.h"

namespace teleop::host {
namespace {

std::map<QString, PluginRecord> by_file(const PluginHost& h) {
  std::map<QString, PluginRecord> m;
  for (const auto& r : h.records()) m[QFileInfo(r.path).fileName()] = r;
  return m;
}

TEST(PluginHost, LoadsEveryShippedPlugin) {
  PluginHost host;
  BlockRegistry reg;
  host.load_all({QStringLiteral(TELEOP_TEST_PLUGIN_DIR)}, reg);
  for (const auto& r : host.records()) {
    // Plugins this build left out (no vendor SDK) are listed from their marker, unloaded.
    if (!r.built) {
      EXPECT_TRUE(r.path.endsWith(QStringLiteral(".unavailable.json"))) << qPrintable(r.path);
      EXPECT_TRUE(r.error.startsWith(QStringLiteral("not built: "))) << qPrintable(r.error);
      continue;
    }
    EXPECT_TRUE(r.loaded) << qPrintable(r.path) << ": " << qPrintable(r.error);
  }
  EXPECT_NE(reg.find(BlockKind::kController, "admittance"), nullptr);
  EXPECT_NE(reg.find(BlockKind::kDevice, "replay"), nullptr);
  EXPECT_NE(reg.find(BlockKind::kRemote, "ideal_point"), nullptr);
  for (const char* fb : {"measured_cosh", "virtual_spring_damper", "none"})
    EXPECT_NE(reg.find(BlockKind::kFeedback, fb), nullptr) << fb;
  // the parameter table came from the metadata, read before instantiation
  const auto* adm = reg.find(BlockKind::kController, "admittance");
  ASSERT_NE(adm, nullptr);
  EXPECT_NE(find_spec(adm->info.params, "saturation.threshold"), nullptr);
}

TEST(PluginHost, ReportsWhyEachBrokenPluginFailedAndCarriesOn) {
  PluginHost host;
  BlockRegistry reg;
  host.load_all({QStringLiteral(TELEOP_FIXTURE_PLUGIN_DIR), QStringLiteral(TELEOP_TEST_PLUGIN_DIR)},
                reg);
  auto recs = by_file(host);
  auto reason = [&](const char* file) {
    return recs.at(QString::fromLatin1(file)).error.toStdString();
  };
  EXPECT_NE(reason("fixture_no_metadata.so").find("no Teleop Console metadata"), std::string::npos);
  EXPECT_NE(
      reason("fixture_wrong_iid.so").find("interface id 'org.teleop-console.ControllerPlugin/0'"),
      std::string::npos);
  EXPECT_NE(
      reason("fixture_api_mismatch.so").find("API version mismatch: plugin built for block API 99"),
      std::string::npos);
  EXPECT_NE(reason("fixture_bad_kind.so").find("'kind' must be"), std::string::npos);
  EXPECT_NE(reason("fixture_not_a_plugin.so").find("not a Qt plugin"), std::string::npos);
  EXPECT_NE(reason("fixture_missing_symbol.so").find("cannot load"), std::string::npos);
  EXPECT_TRUE(recs.at("fixture_configure_error.so").loaded);  // fails later, at configure time
  // the good plugins still loaded
  EXPECT_NE(reg.find(BlockKind::kController, "admittance"), nullptr);
  EXPECT_TRUE(recs.at("controller_admittance.so").loaded);
}

TEST(PluginHost, ConfigureErrorsReachTheUserWithThePluginsReason) {
  PluginHost host;
  BlockRegistry reg;
  host.load_all({QStringLiteral(TELEOP_TEST_PLUGIN_DIR)}, reg);
  host.load_file(QStringLiteral(TELEOP_FIXTURE_PLUGIN_DIR "/fixture_configure_error.so"), reg);
  const std::string yaml = "device: { plugin: replay, file: " TELEOP_SOURCE_STYLUS
                           " }\ncontroller: { plugin: fixture_refuses }\n";
  const Scenario sc = load_scenario_text(yaml, "s.yaml", "/", {}, reg);
  try {
    Session s(sc, reg);
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "fixture_refuses' rejected its parameters: gain: this fixture always refuses"),
              std::string::npos)
        << e.what();
  }
}

TEST(PluginHost, SearchPathNeverIncludesTheCurrentDirectory) {
  const QString cwd = QDir::currentPath();
  qputenv("TELEOP_PLUGIN_PATH", QByteArray("::") + TELEOP_FIXTURE_PLUGIN_DIR + ":");
  const QStringList path = PluginHost::search_path({});
  qunsetenv("TELEOP_PLUGIN_PATH");
  EXPECT_FALSE(path.contains(QFileInfo(cwd).canonicalFilePath()) &&
               QFileInfo(cwd).canonicalFilePath() !=
                   QFileInfo(TELEOP_TEST_PLUGIN_DIR).canonicalFilePath());
  EXPECT_TRUE(
      path.contains(QFileInfo(QStringLiteral(TELEOP_FIXTURE_PLUGIN_DIR)).canonicalFilePath()));
  EXPECT_EQ(path.first(), QFileInfo(QStringLiteral(TELEOP_TEST_PLUGIN_DIR)).canonicalFilePath());
}

}  // namespace
}  // namespace teleop::host
