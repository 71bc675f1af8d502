#pragma once
/// \file Handwriting quality of a run: the chalk trace (tool-tip positions while the normal force
/// is above kTraceForceThreshold) against the strokes the operator intended, compared in the
/// board plane of the device frame H_b (x, y). The trace is mapped back through the 1:1 mapping
/// (p_Hb = p_stylus0 + R^T (p_Rb - p_robot0)), so robot compliance, filtering and saturation all
/// show up as distance from the intent.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "teleop/core/blocks.h"
#include "teleop/core/mapping.h"
#include "teleop/engine/tick_record.h"

namespace teleop {

/// Figures of the written text (only meaningful when `available`).
struct HandwritingSummary {
  bool available = false;           ///< the device knew its intent and the mapping engaged
  int intended_strokes = 0;         ///< pen-down strokes of the intended text
  int written_segments = 0;         ///< contiguous chalk lines actually written
  int stroke_breaks = 0;            ///< written_segments beyond intended_strokes (0 if fewer)
  double rms_distance_m = 0.0;      ///< RMS distance of the trace from the nearest intended stroke
  double coverage = 0.0;            ///< fraction of the intended stroke length written (within tol)
  double height_width_ratio = 0.0;  ///< mean letter height/width of the trace
  double intended_height_width_ratio = 0.0;  ///< the same of the intended letters
};

/// Collects the chalk trace tick by tick (on the writer thread: it may allocate) and scores it.
class HandwritingRecorder {
 public:
  /// Distance within which an intended point counts as written (chalk line half-width).
  static constexpr double kCoverageTolerance = 0.002;
  /// A pen-up of at least this many ticks splits two written segments.
  static constexpr int kSegmentGapTicks = 5;
  /// ... and the tip must have moved at least this far across the board meanwhile (m).
  static constexpr double kVisibleGap = 0.001;
  /// A pen-up counts as a stroke break when both ends lie within this of the same intended
  /// stroke and this far from its ends (m).
  static constexpr double kBreakNear = 0.003;

  /// Points kept at most (0.2 mm apart: 40 m of writing); later points are dropped.
  static constexpr size_t kMaxPoints = 200000;

  /// Allocates the points and writes them once (resize, then clear keeps the capacity), so the
  /// pages are resident from the start and a long run's memory does not grow as they fill.
  HandwritingRecorder() {
    points_.resize(kMaxPoints, Point{Vec3::Zero(), 0});
    points_.clear();
  }
  /// Adds the tick's tool tip when it writes (normal force above the trace threshold).
  void add(const TickRecord& r) noexcept;
  /// Scores the trace against `intent` with the mapping state captured at engagement.
  HandwritingSummary summarize(const std::vector<IntendedStroke>& intent,
                               const StylusMapping::Params& mapping,
                               const StylusMapping::State& mapping_state) const;

 private:
  int count_breaks(const std::vector<IntendedStroke>& intent,
                   const std::vector<Eigen::Vector2d>& trace) const;
  struct Point {
    Vec3 p;  ///< tool tip, R_b
    int segment;
  };
  std::vector<Point> points_;
  std::int64_t last_tick_ = -1000000;
  Vec3 last_p_ = Vec3::Zero();
  int segments_ = 0;
};

}  // namespace teleop
