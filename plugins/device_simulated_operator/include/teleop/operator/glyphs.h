#pragma once
/// \file Handwriting intent geometry: text laid out as single-stroke Hershey glyphs.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace teleop::op {

/// A 2-D point in the board plane (metres).
using Vec2 = Eigen::Vector2d;

/// One pen-down stroke: a polyline and its cumulative arc length (cum_length[0] = 0).
struct Stroke {
  std::vector<Vec2> points;        ///< at least two points, board-plane metres
  std::vector<double> cum_length;  ///< same size as points
  int glyph = 0;                   ///< index of the character in the text this stroke belongs to

  /// Total arc length (m).
  double length() const noexcept { return cum_length.empty() ? 0.0 : cum_length.back(); }
  /// Point at arc length s (clamped to [0, length()]); binary search, no allocation.
  Vec2 at(double s) const noexcept;
};

/// Axis-aligned box of one character in the board plane.
struct GlyphBox {
  char character = ' ';
  Vec2 min = Vec2::Zero();  ///< lower-left corner (baseline at y = min.y for capitals)
  Vec2 max = Vec2::Zero();  ///< upper-right corner
};

/// Text as strokes, in writing order, with the letter boxes.
struct TextLayout {
  std::vector<Stroke> strokes;
  std::vector<GlyphBox> boxes;  ///< one per non-blank character
  double width = 0.0;           ///< total advance width (m)
};

/// Lays `text` out with the system-installed Hershey font `font` (e.g. "futural"), scaled so the
/// cap height (21 Hershey units) is `letter_height` metres, baseline-left at the origin, x to the
/// right, y up. Spaces advance without strokes. Throws ConfigError naming `text` or `font` when
/// the font cannot be loaded or a character has no glyph.
TextLayout layout_hershey_text(const std::string& text, const std::string& font,
                               double letter_height);

/// Hershey units of the cap height of the Roman/Futura fonts.
inline constexpr double kHersheyCapHeight = 21.0;

}  // namespace teleop::op
