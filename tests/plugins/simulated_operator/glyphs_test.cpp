// Hershey text layout: stroke counts and letter boxes.
#include "teleop/operator/glyphs.h"

#include <gtest/gtest.h>

#include "teleop/core/param.h"

namespace teleop::op {
namespace {

TEST(OperatorGlyphs, AcgHasSixStrokesInsideTheLetterBoxes) {
  const double h = 0.03;
  const TextLayout t = layout_hershey_text("ACG", "futural", h);
  // futural: A = two legs + crossbar, C = one arc, G = arc + bar.
  ASSERT_EQ(t.strokes.size(), 6u);
  int per_glyph[3] = {0, 0, 0};
  for (const Stroke& s : t.strokes) ++per_glyph[s.glyph];
  EXPECT_EQ(per_glyph[0], 3);
  EXPECT_EQ(per_glyph[1], 1);
  EXPECT_EQ(per_glyph[2], 2);

  ASSERT_EQ(t.boxes.size(), 3u);
  const double eps = 1e-9;
  for (std::size_t i = 0; i < 3; ++i) {
    const GlyphBox& b = t.boxes[i];
    EXPECT_EQ(b.character, "ACG"[i]);
    // Capitals sit on the baseline and reach the cap height.
    EXPECT_NEAR(b.min.y(), 0.0, eps);
    EXPECT_NEAR(b.max.y(), h, eps);
    EXPECT_LT(b.max.x() - b.min.x(), h);  // narrower than tall
    if (i > 0) {
      EXPECT_GT(b.min.x(), t.boxes[i - 1].max.x());  // left to right, no overlap
    }
  }
  for (const Stroke& s : t.strokes) {
    const GlyphBox& b = t.boxes[static_cast<std::size_t>(s.glyph)];
    ASSERT_EQ(s.points.size(), s.cum_length.size());
    EXPECT_GT(s.length(), 0.0);
    for (const Vec2& p : s.points) {
      EXPECT_GE(p.x(), b.min.x() - eps);
      EXPECT_LE(p.x(), b.max.x() + eps);
      EXPECT_GE(p.y(), -eps);
      EXPECT_LE(p.y(), h + eps);
    }
  }
  EXPECT_GT(t.width, t.boxes.back().max.x());
  EXPECT_LT(t.width, 0.16);  // fits the Touch workspace width
}

TEST(OperatorGlyphs, StrokeInterpolatesAlongArcLength) {
  const TextLayout t = layout_hershey_text("A", "futural", 0.021);  // 1 mm per Hershey unit
  const Stroke& leg = t.strokes[0];                                 // (9,21) -> (1,0)
  EXPECT_TRUE(leg.at(0.0).isApprox(leg.points.front()));
  EXPECT_TRUE(leg.at(1.0).isApprox(leg.points.back()));
  EXPECT_TRUE(leg.at(0.5 * leg.length()).isApprox(0.5 * (leg.points.front() + leg.points.back())));
}

TEST(OperatorGlyphs, SpacesAdvanceWithoutStrokes) {
  const TextLayout a = layout_hershey_text("AC", "futural", 0.03);
  const TextLayout b = layout_hershey_text("A C", "futural", 0.03);
  EXPECT_EQ(a.strokes.size(), b.strokes.size());
  EXPECT_GT(b.width, a.width);
}

TEST(OperatorGlyphs, ErrorsNameTheKey) {
  try {
    layout_hershey_text("ACG", "no_such_font", 0.03);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'font'"), std::string::npos);
  }
  try {
    layout_hershey_text("A\x01", "futural", 0.03);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'text'"), std::string::npos);
  }
  EXPECT_THROW(layout_hershey_text("", "futural", 0.03), ConfigError);
}

}  // namespace
}  // namespace teleop::op
