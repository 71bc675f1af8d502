#include <gtest/gtest.h>

#include "teleop/replay/replay_device.h"

namespace teleop {
namespace {

std::string error_of(const std::string& text) {
  try {
    replay::parse_stylus_csv(text, "stylus.csv");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

const std::string kHeader = "t,x,y,z,qx,qy,qz,qw\n";

TEST(ReplayCsv, ErrorsNameTheLineAndColumn) {
  EXPECT_NE(error_of("a,b\n").find("stylus.csv:1: expected the header"), std::string::npos);
  std::string m = error_of(kHeader + "0,0,0,0,0,0,0,1\n0.1,0,zero,0,0,0,0,1\n");
  EXPECT_NE(m.find("stylus.csv:3: column 'y'"), std::string::npos) << m;
  m = error_of(kHeader + "0,0,0,0,0,0,0\n");
  EXPECT_NE(m.find("stylus.csv:2: expected 8 columns"), std::string::npos) << m;
  m = error_of(kHeader + "0,0,0,0,0,0,0,1,5\n");
  EXPECT_NE(m.find("expected 8 columns, got more"), std::string::npos) << m;
  m = error_of(kHeader + "0.2,0,0,0,0,0,0,1\n0.1,0,0,0,0,0,0,1\n");
  EXPECT_NE(m.find("stylus.csv:3: column 't': times must increase"), std::string::npos) << m;
  m = error_of(kHeader + "0,0,0,0,0,0,0,2\n");
  EXPECT_NE(m.find("not unit length"), std::string::npos) << m;
  m = error_of(kHeader + "0,nan,0,0,0,0,0,1\n");
  EXPECT_NE(m.find("column 'x': expected a finite number"), std::string::npos) << m;
  EXPECT_NE(error_of("").find("empty file"), std::string::npos);
  EXPECT_NE(error_of(kHeader).find("no samples"), std::string::npos);
}

TEST(ReplayCsv, SamplesAreHeldNotInterpolated) {
  const std::string path = ::testing::TempDir() + "/hold.csv";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs((kHeader + "0.002,0,0,0,0,0,0,1\n0.005,0.01,0,0,0,0,0,1\n").c_str(), f);
    std::fclose(f);
  }
  ParamValues v = ParamValues::defaults(replay::block_info().params);
  v.set_text("file", path, ParamType::kPath);
  BlockContext ctx;
  auto dev = replay::make_device(v, ctx);
  DeviceSample s;
  dev->read(0, s);
  EXPECT_FALSE(s.valid);  // before the first recorded sample
  dev->read(2, s);
  EXPECT_TRUE(s.valid);
  EXPECT_EQ(s.stylus.p.x(), 0.0);
  dev->read(4, s);
  EXPECT_EQ(s.stylus.p.x(), 0.0);  // held, not interpolated towards 0.01
  dev->read(5, s);
  EXPECT_EQ(s.stylus.p.x(), 0.01);
  dev->read(1000, s);
  EXPECT_EQ(s.stylus.p.x(), 0.01);
}

}  // namespace
}  // namespace teleop
