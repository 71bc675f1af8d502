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

/// Loading `yaml` (with `sets`) fails with a ScenarioError whose message holds every one of
/// `parts`.
void expect_error(const std::string& yaml, std::initializer_list<const char*> parts,
                  const std::vector<std::string>& sets = {}) {
  SCOPED_TRACE(yaml);
  const std::string msg = error_of(yaml, sets);
  for (const char* part : parts) EXPECT_NE(msg.find(part), std::string::npos) << msg;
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
  expect_error("name: x\ncontroller: { plugin: admittance\nfeedback: 3\n",
               {"test.yaml:", "YAML syntax error"});
}

TEST(ScenarioLoader, UnknownKeysAreErrorsWithASuggestion) {
  expect_error("name: x\ncontroller:\n  plugin: admittance\n  stifness: 3\n",
               {"test.yaml:4:3", "controller.stifness", "did you mean 'stiffness'"});
}

TEST(ScenarioLoader, NestedKeysAreValidatedToo) {
  expect_error("controller:\n  saturation: { enabled: true, treshold: [1, 2, 3] }\n",
               {"controller.saturation.treshold", "did you mean 'threshold'"});
}

TEST(ScenarioLoader, UnknownSectionsAreErrors) {
  expect_error("name: x\nfeedbak: {}\n", {"test.yaml:2:1", "did you mean 'feedback'"});
}

TEST(ScenarioLoader, WrongTypesSayWhatWasExpected) {
  expect_error("controller: { stiffness: [1, 2] }\n",
               {"controller.stiffness", "list of 3 numbers"});
  expect_error("duration: soon\n", {"key 'duration'", "expected a number"});
  expect_error("controller: { saturation: { enabled: maybe } }\n", {"true or false"});
  expect_error("mapping: { rotation: [[1, 0, 0], [0, 1, 0]] }\n", {"3 rows of 3 numbers"});
}

TEST(ScenarioLoader, OutOfRangeValuesAreRejected) {
  expect_error("filter: { window: 0 }\n", {"test.yaml:1:19", "outside the range [1, 10000]"});
  expect_error("rate_hz: 1000.5\n", {"integer"});
}

TEST(ScenarioLoader, UnknownPluginsListTheAvailableOnes) {
  expect_error("feedback: { plugin: virtual_spring }\n",
               {"feedback.plugin", "available: measured_cosh, none, virtual_spring_damper"});
}

TEST(ScenarioLoader, ImproperRotationIsRejected) {
  expect_error("mapping: { rotation: [[1, 0, 0], [0, 1, 0], [0, 0, -1]] }\n", {"mapping.rotation"});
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
  expect_error("", {"--set controller.stifness", "did you mean 'stiffness'"},
               {"controller.stifness=3"});
  expect_error("", {"key.path=value"}, {"noequals"});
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
