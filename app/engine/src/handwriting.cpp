#include "teleop/engine/handwriting.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "teleop/engine/run_writer.h"

namespace teleop {

namespace {

using P2 = Eigen::Vector2d;

// Squared distance from q to the segment [a, b].
double dist2_to_segment(const P2& q, const P2& a, const P2& b) {
  const P2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + u * ab - q).squaredNorm();
}

struct Box {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  int n = 0;
  void add(const P2& q) {
    x0 = std::min(x0, q.x()), x1 = std::max(x1, q.x());
    y0 = std::min(y0, q.y()), y1 = std::max(y1, q.y());
    ++n;
  }
};

// Mean height/width over letters whose box is at least 1 mm wide.
double mean_ratio(const std::vector<Box>& boxes) {
  double sum = 0.0;
  int n = 0;
  for (const Box& b : boxes) {
    if (b.n < 2 || b.x1 - b.x0 < 1e-3) continue;
    sum += (b.y1 - b.y0) / (b.x1 - b.x0);
    ++n;
  }
  return n ? sum / n : 0.0;
}

// Where q is closest to the intent: stroke index, arc length along it, stroke length.
struct OnIntent {
  int stroke = -1;
  double s = 0.0, length = 0.0, dist2 = std::numeric_limits<double>::infinity();
};

OnIntent nearest_on_intent(const std::vector<IntendedStroke>& intent, const P2& q) {
  OnIntent best;
  for (size_t k = 0; k < intent.size(); ++k) {
    const auto& pts = intent[k].points;
    double arc = 0.0, at = 0.0, d2min = std::numeric_limits<double>::infinity();
    for (size_t i = 1; i < pts.size(); ++i) {
      const P2 a = pts[i - 1].head<2>(), b = pts[i].head<2>();
      const P2 ab = b - a;
      const double len = ab.norm();
      const double u = len > 0.0 ? std::clamp((q - a).dot(ab) / (len * len), 0.0, 1.0) : 0.0;
      const double d2 = (a + u * ab - q).squaredNorm();
      if (d2 < d2min) d2min = d2, at = arc + u * len;
      arc += len;
    }
    if (d2min < best.dist2) best = {static_cast<int>(k), at, arc, d2min};
  }
  return best;
}

}  // namespace

int HandwritingRecorder::count_breaks(const std::vector<IntendedStroke>& intent,
                                      const std::vector<Eigen::Vector2d>& trace) const {
  // A break: the chalk left the board in the middle of a stroke, i.e. a written segment ends and
  // the next begins on the same intended stroke, both away from its ends (pen lifts between
  // strokes and stray touches during travel do not count).
  int breaks = 0;
  const double near2 = kBreakNear * kBreakNear;
  for (size_t i = 1; i < points_.size(); ++i) {
    if (points_[i].segment == points_[i - 1].segment) continue;
    const OnIntent a = nearest_on_intent(intent, trace[i - 1]);
    const OnIntent b = nearest_on_intent(intent, trace[i]);
    const auto interior = [](const OnIntent& o) {
      return o.s > kBreakNear && o.s < o.length - kBreakNear;
    };
    if (a.stroke == b.stroke && a.dist2 < near2 && b.dist2 < near2 && interior(a) && interior(b)) {
      ++breaks;
    }
  }
  return breaks;
}

void HandwritingRecorder::add(const TickRecord& r) noexcept {
  if (!(r.normal_force > kTraceForceThreshold)) return;
  const Vec3 p(r.p_ee[0], r.p_ee[1], r.p_ee[2]);
  // A new segment needs a pen-up long enough and a visible gap: a touchdown bounce on the same
  // spot does not break the line.
  if (points_.empty() || (r.tick - last_tick_ >= kSegmentGapTicks &&
                          (p - last_p_).squaredNorm() >= kVisibleGap * kVisibleGap)) {
    ++segments_;
  }
  last_tick_ = r.tick;
  last_p_ = p;
  // Keep a point every 0.2 mm of travel: enough for 2 mm tolerances, bounded cost.
  if (!points_.empty() && points_.back().segment == segments_ &&
      (points_.back().p - p).squaredNorm() < 0.0002 * 0.0002) {
    return;
  }
  if (points_.size() < kMaxPoints) points_.push_back({p, segments_});  // reserved: no throw
}

HandwritingSummary HandwritingRecorder::summarize(const std::vector<IntendedStroke>& intent,
                                                  const StylusMapping::Params& mapping,
                                                  const StylusMapping::State& ms) const {
  HandwritingSummary s;
  s.intended_strokes = static_cast<int>(intent.size());
  s.written_segments = segments_;
  if (intent.empty() || !ms.engaged) return s;
  s.available = true;

  int letters = 0;
  for (const IntendedStroke& st : intent) letters = std::max(letters, st.letter + 1);
  std::vector<Box> written_boxes(static_cast<size_t>(letters));
  std::vector<Box> intended_boxes(static_cast<size_t>(letters));
  for (const IntendedStroke& st : intent) {
    for (const Vec3& q : st.points) intended_boxes[static_cast<size_t>(st.letter)].add(q.head<2>());
  }

  // The trace in the device board plane.
  std::vector<P2> trace;
  trace.reserve(points_.size());
  const Mat3 Rt = mapping.R_hb_to_rb.transpose();
  for (const Point& pt : points_) {
    trace.push_back((ms.p_stylus0 + Rt * (pt.p - ms.p_robot0)).head<2>());
  }

  // Distance of every written point to the nearest intended stroke; the letter it belongs to.
  double sum2 = 0.0;
  for (const P2& q : trace) {
    double best = std::numeric_limits<double>::infinity();
    int letter = 0;
    for (const IntendedStroke& st : intent) {
      for (size_t i = 1; i < st.points.size(); ++i) {
        const double d2 = dist2_to_segment(q, st.points[i - 1].head<2>(), st.points[i].head<2>());
        if (d2 < best) best = d2, letter = st.letter;
      }
    }
    sum2 += best;
    written_boxes[static_cast<size_t>(letter)].add(q);
  }
  s.rms_distance_m = trace.empty() ? 0.0 : std::sqrt(sum2 / static_cast<double>(trace.size()));

  // Coverage: intended strokes sampled every 0.5 mm; a sample is written when a trace point lies
  // within the tolerance.
  const double step = 0.0005, tol2 = kCoverageTolerance * kCoverageTolerance;
  double total = 0.0, covered = 0.0;
  for (const IntendedStroke& st : intent) {
    for (size_t i = 1; i < st.points.size(); ++i) {
      const P2 a = st.points[i - 1].head<2>(), b = st.points[i].head<2>();
      const double len = (b - a).norm();
      const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
      for (int k = 0; k < n; ++k) {
        const P2 q = a + (b - a) * ((k + 0.5) / n);
        const bool hit = std::any_of(trace.begin(), trace.end(),
                                     [&](const P2& w) { return (w - q).squaredNorm() <= tol2; });
        total += len / n;
        if (hit) covered += len / n;
      }
    }
  }
  s.stroke_breaks = count_breaks(intent, trace);
  s.coverage = total > 0.0 ? covered / total : 0.0;
  s.height_width_ratio = mean_ratio(written_boxes);
  s.intended_height_width_ratio = mean_ratio(intended_boxes);
  return s;
}

}  // namespace teleop
