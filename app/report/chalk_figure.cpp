#include "chalk_figure.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "figure_style.h"

namespace teleop::report {
namespace {

const QColor kBoard(0x2B, 0x4A, 0x38);
const QColor kBoardDark(0x1F, 0x38, 0x2A);
const QColor kFrame(0x6B, 0x4A, 0x2B);
const QColor kChalk(0xF4, 0xF1, 0xE8);
constexpr int kFramePx = 16;
/// Normal force drawn at full width and opacity (N): the freehand mean's order of magnitude.
constexpr double kFullForceN = 8.0;

/// The blackboard surface: a soft vertical gradient, faint smudges, a wooden frame.
void paint_board(QPainter& p, const QRect& area, std::mt19937& rng) {
  p.fillRect(area, kFrame);
  const QRect inner = area.adjusted(kFramePx, kFramePx, -kFramePx, -kFramePx);
  QLinearGradient gradient(inner.topLeft(), inner.bottomLeft());
  gradient.setColorAt(0, kBoard.lighter(108));
  gradient.setColorAt(1, kBoardDark);
  p.fillRect(inner, gradient);
  std::uniform_real_distribution<double> u(0, 1);
  p.setPen(Qt::NoPen);
  for (int i = 0; i < 9; ++i) {  // old, wiped chalk: soft-edged haze
    const QPointF centre(inner.left() + u(rng) * inner.width(),
                         inner.top() + u(rng) * inner.height());
    const double r = inner.width() * (0.15 + 0.25 * u(rng));
    QRadialGradient haze(centre, r);
    QColor c = kChalk;
    c.setAlpha(5 + static_cast<int>(7 * u(rng)));
    haze.setColorAt(0, c);
    c.setAlpha(0);
    haze.setColorAt(1, c);
    p.setBrush(haze);
    p.drawEllipse(centre, r, r);
  }
  p.setPen(QPen(QColor(0x3E, 0x2A, 0x18), 2));
  p.setBrush(Qt::NoBrush);
  p.drawRect(inner);
}

/// Grain: tiny board-coloured specks over the chalk, so strokes look dusty, not inked.
void add_grain(QPainter& p, const QRect& inner, std::mt19937& rng, double density) {
  std::uniform_real_distribution<double> u(0, 1);
  const int specks = static_cast<int>(density * inner.width() * inner.height());
  p.setPen(Qt::NoPen);
  QColor speck = kBoard;
  for (int i = 0; i < specks; ++i) {
    speck.setAlpha(50 + static_cast<int>(110 * u(rng)));
    p.setBrush(speck);
    const double r = 0.35 + 0.6 * u(rng);
    p.drawEllipse(
        QPointF(inner.left() + u(rng) * inner.width(), inner.top() + u(rng) * inner.height()), r,
        r);
  }
}

/// The nicest scale-bar length (m) not longer than `max_m`: 1, 2 or 5 × 10^k cm.
double scale_bar_length(double max_m) {
  double best = 0.005;
  for (double decade = 0.001; decade < 10; decade *= 10) {
    for (double m : {1.0, 2.0, 5.0}) {
      if (m * decade <= max_m) best = m * decade;
    }
  }
  return best;
}

void draw_strokes(QPainter& p, const Strokes& strokes, const QTransform& to_px, double px_per_m,
                  std::mt19937& rng) {
  std::uniform_real_distribution<double> texture(0.7, 1.0);  // uneven chalk deposit
  // 1.8 mm chalk at full force, 0.6 mm at none; opacity 30 % .. 85 %.
  const double full_width = std::max(1.5, 0.0018 * px_per_m);
  for (int pass = 0; pass < 2; ++pass) {  // a soft dusty halo, then the core
    for (const auto& stroke : strokes) {
      for (size_t i = 0; i + 1 < stroke.size(); ++i) {
        const double f = std::clamp(std::fabs(stroke[i].normal_force) / kFullForceN, 0.0, 1.0);
        QColor c = kChalk;
        const double width = full_width * (0.35 + 0.65 * f) * (pass == 0 ? 1.45 : 1.0);
        c.setAlphaF(pass == 0 ? 0.10 + 0.10 * f : (0.30 + 0.55 * f) * texture(rng));
        p.setPen(QPen(c, width, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        p.drawLine(to_px.map(QPointF(stroke[i].x, stroke[i].y)),
                   to_px.map(QPointF(stroke[i + 1].x, stroke[i + 1].y)));
      }
      if (stroke.size() == 1) {  // a dot
        p.setPen(QPen(kChalk, full_width, Qt::SolidLine, Qt::RoundCap));
        p.drawPoint(to_px.map(QPointF(stroke[0].x, stroke[0].y)));
      }
    }
  }
}

}  // namespace

QRectF chalk_extent(const std::vector<const ChalkPanel*>& panels) {
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const ChalkPanel* panel : panels) {
    for (const auto& stroke : panel->strokes) {
      for (const TracePoint& pt : stroke) {
        x0 = std::min(x0, pt.x);
        x1 = std::max(x1, pt.x);
        y0 = std::min(y0, pt.y);
        y1 = std::max(y1, pt.y);
      }
    }
  }
  if (x0 > x1) return {-0.05, -0.05, 0.1, 0.1};
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  const double w = std::max(0.02, 1.2 * (x1 - x0)), h = std::max(0.02, 1.2 * (y1 - y0));
  return {cx - w / 2, cy - h / 2, w, h};
}

QImage draw_blackboard(const ChalkPanel& panel, const QRectF& extent, int width, int height) {
  QImage image(width, height, QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::white);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  std::mt19937 rng(12345);  // the same texture every time
  const QRect area(0, 0, width, height);
  paint_board(p, area, rng);
  const QRect inner = area.adjusted(kFramePx, kFramePx, -kFramePx, -kFramePx);
  // Equal scale in x and y; room for the label above and the scale bar below.
  const QRectF room = QRectF(inner).adjusted(30, 70, -30, -80);
  const double px_per_m = std::min(room.width() / extent.width(), room.height() / extent.height());
  QTransform to_px;  // board (x right, y up) -> image (y down), centred in `room`
  to_px.translate(room.center().x(), room.center().y());
  to_px.scale(px_per_m, -px_per_m);
  to_px.translate(-extent.center().x(), -extent.center().y());
  draw_strokes(p, panel.strokes, to_px, px_per_m, rng);
  add_grain(p, inner, rng, 0.045);

  size_t points = 0;
  for (const auto& s : panel.strokes) points += s.size();
  p.setFont(figure_font(std::clamp(height / 45.0, 11.0, 18.0), true));
  p.setPen(kChalk);
  const QRect label_box = inner.adjusted(24, 14, -24, 0);
  p.drawText(label_box, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, panel.label);
  if (points == 0) {
    p.drawText(inner, Qt::AlignCenter, QStringLiteral("no chalk trace"));
  }
  // Scale bar, bottom right.
  const double bar_m = scale_bar_length(0.25 * room.width() / px_per_m);
  const double bar_px = bar_m * px_per_m;
  const QPointF right(inner.right() - 36, inner.bottom() - 40);
  p.setPen(QPen(kChalk, 4, Qt::SolidLine, Qt::FlatCap));
  p.drawLine(right - QPointF(bar_px, 0), right);
  p.setPen(QPen(kChalk, 2));
  p.drawLine(right - QPointF(bar_px, 7), right - QPointF(bar_px, -7));
  p.drawLine(right - QPointF(0, 7), right + QPointF(0, 7));
  p.setFont(figure_font(std::clamp(height / 60.0, 10.0, 15.0)));
  p.drawText(QRectF(right.x() - bar_px, right.y() + 8, bar_px, 24), Qt::AlignHCenter | Qt::AlignTop,
             QStringLiteral("%1 cm").arg(bar_m * 100, 0, 'g', 3));
  p.end();
  return image;
}

bool write_chalk_figure(const ChalkPanel& panel, const QRectF& extent, const QString& path) {
  return draw_blackboard(panel, extent, kFigureWidth, kFigureHeight).save(path, "PNG", kPngQuality);
}

bool write_chalk_composite(const std::vector<const ChalkPanel*>& panels, const QString& path) {
  if (panels.empty()) return false;
  const QRectF extent = chalk_extent(panels);
  const int n = static_cast<int>(panels.size());
  const int gap = 12;
  const int panel_w = n == 1 ? kFigureWidth : std::max(560, (2 * kFigureWidth) / n);
  const int panel_h =
      std::clamp(static_cast<int>(panel_w * extent.height() / extent.width()) + 170, 360, 1100);
  QImage image(n * panel_w + (n + 1) * gap, panel_h + 2 * gap, QImage::Format_RGB32);
  image.fill(Qt::white);
  QPainter p(&image);
  for (int i = 0; i < n; ++i) {
    p.drawImage(gap + i * (panel_w + gap), gap,
                draw_blackboard(*panels[static_cast<size_t>(i)], extent, panel_w, panel_h));
  }
  p.end();
  return image.save(path, "PNG", kPngQuality);
}

}  // namespace teleop::report
