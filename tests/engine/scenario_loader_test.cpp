#include <gtest/gtest.h>

#include "builtin_registry.h"
#include "teleop/engine/scenario.h"

namespace teleop {
namespace {

const std::string kDemo = TELEOP_SOURCE_DIR "/resources/scenarios/ideal-wall-demo.yaml";

Scenario load_text(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  static const BlockRegistry reg = test::builtin_registry();
  return load_scenario_text(yaml, "test.yaml", "/base", sets, reg);
}

std::string error_of(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  try {
    load_text(yaml, sets);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ScenarioLoader, LoadsTheDemoWithEveryDefaultFilledIn) {
  const Scenario s = load_scenario(kDemo, {}, test::builtin_registry());
  EXPECT_EQ(s.name, "Ideal wall demo");
  EXPECT_EQ(s.rate_hz, 1000);
  EXPECT_EQ(s.controller.plugin, "admittance");
  EXPECT_EQ(s.controller.values.vec3("stiffness"), Vec3(500, 500, 500));
  EXPECT_TRUE(s.controller.values.flag("saturation.enabled"));
  EXPECT_EQ(s.remote.values.scalar("wall.stiffness"), 2.0e4);
  // relative paths resolve against the scenario file
  EXPECT_EQ(s.device.values.text("file"),
            TELEOP_SOURCE_DIR "/resources/scenarios/ideal-wall-demo-stylus.csv");
}

TEST(ScenarioLoader, SyntaxErrorsNameTheLine) {
  const std::string msg = error_of("name: x\ncontroller: { plugin: admittance\nfeedback: 3\n");
  EXPECT_NE(msg.find("test.yaml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("YAML syntax error"), std::string::npos) << msg;
}

TEST(ScenarioLoader, UnknownKeysAreErrorsWithASuggestion) {
  const std::string msg = error_of("name: x\ncontroller:\n  plugin: admittance\n  stifness: 3\n");
  EXPECT_NE(msg.find("test.yaml:4:3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("controller.stifness"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'stiffness'"), std::string::npos) << msg;
}

TEST(ScenarioLoader, NestedKeysAreValidatedToo) {
  const std::string msg =
      error_of("controller:\n  saturation: { enabled: true, treshold: [1, 2, 3] }\n");
  EXPECT_NE(msg.find("controller.saturation.treshold"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'threshold'"), std::string::npos) << msg;
}

TEST(ScenarioLoader, UnknownSectionsAreErrors) {
  const std::string msg = error_of("name: x\nfeedbak: {}\n");
  EXPECT_NE(msg.find("test.yaml:2:1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'feedback'"), std::string::npos) << msg;
}

TEST(ScenarioLoader, WrongTypesSayWhatWasExpected) {
  std::string msg = error_of("controller: { stiffness: [1, 2] }\n");
  EXPECT_NE(msg.find("controller.stiffness"), std::string::npos) << msg;
  EXPECT_NE(msg.find("list of 3 numbers"), std::string::npos) << msg;
  msg = error_of("duration: soon\n");
  EXPECT_NE(msg.find("key 'duration'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected a number"), std::string::npos) << msg;
  msg = error_of("controller: { saturation: { enabled: maybe } }\n");
  EXPECT_NE(msg.find("true or false"), std::string::npos) << msg;
  msg = error_of("mapping: { rotation: [[1, 0, 0], [0, 1, 0]] }\n");
  EXPECT_NE(msg.find("3 rows of 3 numbers"), std::string::npos) << msg;
}

TEST(ScenarioLoader, OutOfRangeValuesAreRejected) {
  std::string msg = error_of("filter: { window: 0 }\n");
  EXPECT_NE(msg.find("test.yaml:1:19"), std::string::npos) << msg;
  EXPECT_NE(msg.find("outside the range [1, 10000]"), std::string::npos) << msg;
  msg = error_of("rate_hz: 1000.5\n");
  EXPECT_NE(msg.find("integer"), std::string::npos) << msg;
}

TEST(ScenarioLoader, UnknownPluginsListTheAvailableOnes) {
  const std::string msg = error_of("feedback: { plugin: virtual_spring }\n");
  EXPECT_NE(msg.find("feedback.plugin"), std::string::npos) << msg;
  EXPECT_NE(msg.find("available: measured_cosh, none, virtual_spring_damper"), std::string::npos)
      << msg;
}

TEST(ScenarioLoader, ImproperRotationIsRejected) {
  const std::string msg = error_of("mapping: { rotation: [[1, 0, 0], [0, 1, 0], [0, 0, -1]] }\n");
  EXPECT_NE(msg.find("mapping.rotation"), std::string::npos) << msg;
}

TEST(ScenarioLoader, SetOverridesAnyKey) {
  const Scenario s = load_text("controller: { stiffness: [1, 1, 1] }\n",
                               {"controller.stiffness=[7, 8, 9]", "seed=42",
                                "controller.saturation.threshold=5", "remote.wall.friction=0.3"});
  EXPECT_EQ(s.controller.values.vec3("stiffness"), Vec3(7, 8, 9));
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.controller.values.vec3("saturation.threshold"), Vec3(5, 5, 5));
  EXPECT_EQ(s.remote.values.scalar("wall.friction"), 0.3);
}

TEST(ScenarioLoader, BadOverridesNameTheCommandLine) {
  std::string msg = error_of("", {"controller.stifness=3"});
  EXPECT_NE(msg.find("--set controller.stifness"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'stiffness'"), std::string::npos) << msg;
  msg = error_of("", {"noequals"});
  EXPECT_NE(msg.find("key.path=value"), std::string::npos) << msg;
}

TEST(ScenarioLoader, ResolvedYamlRoundTrips) {
  const Scenario a =
      load_scenario(kDemo, {"controller.mass=[1.1, 2.2, 3.3]"}, test::builtin_registry());
  const std::string y = to_yaml(a);
  const Scenario b = load_text(y);
  EXPECT_EQ(to_yaml(b), y);
  EXPECT_EQ(b.controller.values.vec3("mass"), Vec3(1.1, 2.2, 3.3));
}

// Found by fuzz_scenario: an empty scenario (no device.file) resolved to `file: ""`, which does
// not load ("expected a file path"). Unset paths are left out of the resolved YAML.
TEST(ScenarioLoader, ResolvedYamlOfAnEmptyScenarioLoadsAgain) {
  const Scenario a = load_text("");
  const std::string y = to_yaml(a);
  EXPECT_EQ(y.find("file:"), std::string::npos) << y;
  const Scenario b = load_text(y);
  EXPECT_EQ(to_yaml(b), y);
}

TEST(ScenarioLoader, MissingFileIsAClearError) {
  try {
    load_scenario("/nonexistent/scenario.yaml", {}, test::builtin_registry());
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scenario.yaml: cannot open"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace teleop
