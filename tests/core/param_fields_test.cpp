// Parameter fields (param_fields.h): one declaration gives the spec and where the value goes.
#include "teleop/core/param_fields.h"

#include <gtest/gtest.h>

namespace teleop {
namespace {

enum class Mode { kSlow, kFast };

struct Inner {
  double gain = 0.5;
};

struct Params {
  double scale = 2.5;
  long long count = 3;
  int button = -1;
  bool enabled = true;
  Vec3 stiffness = Vec3(1.0, 2.0, 3.0);
  Mat3 rotation = Mat3::Identity();
  std::string font = "futural";
  std::string file = "a.csv";
  Mode mode = Mode::kFast;
  Inner inner;
  double not_a_parameter = 7.0;
};

ParamFields<Params> fields() {
  return join<Params>({
      {field("scale", "", &Params::scale, 0.0, 10.0, "A scalar."),
       field("count", "", &Params::count, 0, 10, "An integer."),
       field("button", "", &Params::button, -1, 31, "An int."),
       field("enabled", &Params::enabled, "A flag."),
       field("stiffness", "N/m", &Params::stiffness, 0.0, 1e3, "A vector."),
       field("rotation", "", &Params::rotation, -1.0, 1.0, "A matrix."),
       field("font", &Params::font, {"futural", "rowmans"}, "A choice of text."),
       path_field("file", &Params::file, "A path."),
       choice_field("mode", &Params::mode, {{"slow", Mode::kSlow}, {"fast", Mode::kFast}},
                    "A choice of enum.")},
      nested(&Params::inner, ParamFields<Inner>{field("inner.gain", "", &Inner::gain, 0.0, 1.0,
                                                      "A member of a member.")}),
  });
}

const ParamSpec& spec(const ParamTable& t, const std::string& name) {
  const ParamSpec* s = find_spec(t, name);
  EXPECT_NE(s, nullptr) << name;
  return *s;
}

std::string error_of(const ParamValues& v) {
  try {
    read_params("block", fields(), v);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<no ConfigError>";
}

TEST(ParamFields, TableTypesAndDefaultsComeFromTheMembers) {
  const ParamTable t = param_table(fields());
  ASSERT_EQ(t.size(), 10u);
  EXPECT_EQ(t[0].name, "scale");  // table order is declaration order
  EXPECT_EQ(spec(t, "scale").type, ParamType::kScalar);
  EXPECT_EQ(spec(t, "scale").default_numbers, std::vector<double>{2.5});
  EXPECT_EQ(spec(t, "scale").max, 10.0);
  EXPECT_EQ(spec(t, "count").type, ParamType::kInt);
  EXPECT_EQ(spec(t, "button").type, ParamType::kInt);
  EXPECT_EQ(spec(t, "button").default_numbers, std::vector<double>{-1.0});
  EXPECT_EQ(spec(t, "enabled").type, ParamType::kBool);
  EXPECT_EQ(spec(t, "stiffness").type, ParamType::kVec3);
  EXPECT_EQ(spec(t, "stiffness").unit, "N/m");
  EXPECT_EQ(spec(t, "stiffness").default_numbers, (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_EQ(spec(t, "rotation").type, ParamType::kMat3);
  EXPECT_EQ(spec(t, "rotation").default_numbers.size(), 9u);
  EXPECT_EQ(spec(t, "font").type, ParamType::kString);
  EXPECT_EQ(spec(t, "font").choices, (std::vector<std::string>{"futural", "rowmans"}));
  EXPECT_EQ(spec(t, "file").type, ParamType::kPath);
  EXPECT_EQ(spec(t, "file").default_text, "a.csv");
  EXPECT_EQ(spec(t, "mode").default_text, "fast");
  EXPECT_EQ(spec(t, "mode").choices, (std::vector<std::string>{"slow", "fast"}));
  EXPECT_EQ(spec(t, "inner.gain").default_numbers, std::vector<double>{0.5});
  // The same spec as the table helpers write by hand.
  const ParamSpec by_hand =
      vec3_param("stiffness", "N/m", Vec3(1.0, 2.0, 3.0), 0.0, 1e3, "A vector.");
  EXPECT_EQ(spec(t, "stiffness").min, by_hand.min);
  EXPECT_EQ(spec(t, "stiffness").description, by_hand.description);
}

TEST(ParamFields, ReadsEveryType) {
  ParamValues v;
  v.set_scalar("scale", 4.0);
  v.set_scalar("count", 7.0);
  v.set_scalar("button", 12.0);
  v.set_flag("enabled", false);
  v.set_vec3("stiffness", Vec3(10.0, 20.0, 30.0));
  Mat3 m;
  m << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  v.set("rotation", ParamValue{ParamType::kMat3, {0, -1, 0, 1, 0, 0, 0, 0, 1}, ""});
  v.set_text("font", "rowmans");
  v.set_text("file", "b.h5", ParamType::kPath);
  v.set_text("mode", "slow");
  v.set_scalar("inner.gain", 0.25);
  Params init;
  init.not_a_parameter = 9.0;
  const Params p = read_params("block", fields(), v, init);
  EXPECT_EQ(p.scale, 4.0);
  EXPECT_EQ(p.count, 7);
  EXPECT_EQ(p.button, 12);
  EXPECT_FALSE(p.enabled);
  EXPECT_EQ(p.stiffness, Vec3(10.0, 20.0, 30.0));
  EXPECT_EQ(p.rotation, m);  // rows as given
  EXPECT_EQ(p.font, "rowmans");
  EXPECT_EQ(p.file, "b.h5");
  EXPECT_EQ(p.mode, Mode::kSlow);
  EXPECT_EQ(p.inner.gain, 0.25);
  EXPECT_EQ(p.not_a_parameter, 9.0);  // members without a field keep the initial value
}

TEST(ParamFields, MissingKeysTakeTheDefaults) {
  ParamValues v;
  v.set_scalar("scale", 1.0);
  const Params p = read_params("block", fields(), v);
  const Params d;
  EXPECT_EQ(p.scale, 1.0);
  EXPECT_EQ(p.count, d.count);
  EXPECT_EQ(p.button, d.button);
  EXPECT_EQ(p.enabled, d.enabled);
  EXPECT_EQ(p.stiffness, d.stiffness);
  EXPECT_EQ(p.rotation, d.rotation);
  EXPECT_EQ(p.font, d.font);
  EXPECT_EQ(p.file, d.file);
  EXPECT_EQ(p.mode, d.mode);
  EXPECT_EQ(p.inner.gain, d.inner.gain);
}

TEST(ParamFields, BadValuesNameTheBlockAndTheKey) {
  ParamValues v;
  v.set_vec3("stiffness", Vec3(1.0, -2.0, 3.0));
  std::string msg = error_of(v);
  EXPECT_NE(msg.find("block: parameter 'stiffness'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("outside the range [0, 1000] N/m"), std::string::npos) << msg;

  v = ParamValues{};
  v.set_scalar("count", 2.5);
  msg = error_of(v);
  EXPECT_NE(msg.find("'count': expected an integer"), std::string::npos) << msg;

  v = ParamValues{};
  v.set_text("mode", "fats");
  msg = error_of(v);
  EXPECT_NE(msg.find("'mode'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'fast'"), std::string::npos) << msg;

  v = ParamValues{};
  v.set_scalar("inner.gain", 2.0);
  EXPECT_NE(error_of(v).find("'inner.gain'"), std::string::npos);

  v = ParamValues{};
  v.set_scalar("scael", 1.0);
  msg = error_of(v);
  EXPECT_NE(msg.find("block: unknown parameter 'scael'; did you mean 'scale'?"), std::string::npos)
      << msg;
}

TEST(ParamFields, CheckParamsValidatesAStructBuiltInCode) {
  Params p;
  EXPECT_NO_THROW(check_params("block", fields(), p));
  p.inner.gain = -1.0;
  try {
    check_params("block", fields(), p);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("block: parameter 'inner.gain': value -1 is outside"),
              std::string::npos)
        << e.what();
  }
  p = Params{};
  p.stiffness.y() = std::nan("");
  EXPECT_THROW(check_params("block", fields(), p), ConfigError);
}

TEST(ParamFields, StoreNamesTheKeyOfAValueOfTheWrongShape) {
  ParamValues v = ParamValues::defaults(param_table(fields()));
  v.set_scalar("stiffness", 1.0);  // not checked: store_params() trusts its input's type
  Params p;
  try {
    store_params(fields(), v, p);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("parameter 'stiffness'"), std::string::npos) << e.what();
  }
  v = ParamValues{};
  EXPECT_THROW(store_params(fields(), v, p), ConfigError);  // "parameter 'scale' is not set"
}

TEST(ParamFields, AChoiceFieldNeedsAChoiceForItsDefault) {
  struct P {
    int level = 5;
  };
  EXPECT_THROW(choice_field("level", &P::level, {{"one", 1}, {"two", 2}}, ""), std::logic_error);
}

}  // namespace
}  // namespace teleop
