#include "teleop/operator/glyphs.h"

extern "C" {  // hersheyfont.h is a C header without its own extern "C"
#include <hersheyfont.h>
}

#include <algorithm>
#include <memory>
#include <mutex>

#include "teleop/core/param.h"

namespace teleop::op {

Vec2 Stroke::at(double s) const noexcept {
  if (points.empty()) return Vec2::Zero();
  if (s <= 0.0) return points.front();
  if (s >= length()) return points.back();
  const auto it = std::upper_bound(cum_length.begin(), cum_length.end(), s);
  const auto i = static_cast<size_t>(it - cum_length.begin());  // cum_length[i-1] <= s < [i]
  const double seg = cum_length[i] - cum_length[i - 1];
  const double u = seg > 0.0 ? (s - cum_length[i - 1]) / seg : 0.0;
  return points[i - 1] + u * (points[i] - points[i - 1]);
}

namespace {
// libhersheyfont is not documented as thread-safe (it reads the font path from the environment
// and parses the .jhf file with stdio); batch mode builds sessions on several threads, so
// loading is serialized. The loaded font is private memory: reading glyphs needs no lock.
std::mutex g_hershey_mutex;

hershey_font* load_font_locked(const std::string& font) {
  const std::lock_guard lock(g_hershey_mutex);
  return hershey_font_load(font.c_str());
}
}  // namespace

TextLayout layout_hershey_text(const std::string& text, const std::string& font,
                               double letter_height) {
  if (text.empty()) throw ConfigError("parameter 'text': the text to write is empty");
  std::unique_ptr<hershey_font, decltype(&hershey_font_free)> hf(load_font_locked(font),
                                                                 &hershey_font_free);
  if (!hf) {
    throw ConfigError("parameter 'font': cannot load Hershey font '" + font +
                      "' (is hershey-fonts-data installed?)");
  }
  const double scale = letter_height / kHersheyCapHeight;
  TextLayout out;
  double pen_x = 0.0;  // advance position, Hershey units
  int index = 0;
  for (const char c : text) {
    const hershey_glyph* g = hershey_font_glyph(hf.get(), static_cast<unsigned char>(c));
    if (g == nullptr || g->width == 0) {
      throw ConfigError(std::string("parameter 'text': font '") + font + "' has no glyph for '" +
                        c + "'");
    }
    GlyphBox box;
    box.character = c;
    box.min = Vec2(1e9, 1e9);
    box.max = Vec2(-1e9, -1e9);
    for (const hershey_path* p = g->paths; p != nullptr; p = p->next) {
      if (p->nverts < 2) continue;
      Stroke s;
      s.glyph = index;
      for (unsigned i = 0; i < p->nverts; ++i) {
        const Vec2 q((pen_x + p->verts[i].x) * scale, p->verts[i].y * scale);
        if (!s.points.empty() && (q - s.points.back()).norm() < 1e-12) continue;
        s.points.push_back(q);
        box.min = box.min.cwiseMin(q);
        box.max = box.max.cwiseMax(q);
      }
      if (s.points.size() < 2) continue;
      s.cum_length.assign(s.points.size(), 0.0);
      for (size_t i = 1; i < s.points.size(); ++i) {
        s.cum_length[i] = s.cum_length[i - 1] + (s.points[i] - s.points[i - 1]).norm();
      }
      out.strokes.push_back(std::move(s));
    }
    if (box.max.x() >= box.min.x()) out.boxes.push_back(box);
    pen_x += g->width;
    ++index;
  }
  out.width = pen_x * scale;
  if (out.strokes.empty()) throw ConfigError("parameter 'text': nothing to write (no strokes)");
  return out;
}

}  // namespace teleop::op
