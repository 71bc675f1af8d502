#pragma once
/// \file Figure kind 3: what was written, drawn like chalk on a green blackboard (trace.csv in
/// the board-surface frame, x right and y up): one stroke per continuous contact, line width
/// and opacity from the normal force, equal aspect ratio, a scale bar in cm. One image per
/// scenario, and a side-by-side composite at a common scale (like the paper's photos).
#include <QImage>
#include <QRectF>
#include <QString>
#include <string>
#include <vector>

#include "trial_data.h"

namespace teleop::report {

/// One blackboard: a scenario's representative trace and its label.
struct ChalkPanel {
  std::string stem;  ///< scenario stem (colours the label underline)
  QString label;     ///< e.g. "C · virtual feedback saturation — seed 2, success"
  Strokes strokes;   ///< the chalk strokes (m, board frame)
};

/// The bounding box (m) of every stroke of `panels`, padded by 10% and at least 2 cm wide and
/// high; a 10 cm square if there are no points.
QRectF chalk_extent(const std::vector<const ChalkPanel*>& panels);

/// Draws `panel` into an image of `width` x `height` px showing the board region `extent` (m)
/// at equal scale in x and y.
QImage draw_blackboard(const ChalkPanel& panel, const QRectF& extent, int width, int height);

/// Writes one panel as a PNG (1600 x 900) showing `extent`; false if writing failed.
bool write_chalk_figure(const ChalkPanel& panel, const QRectF& extent, const QString& path);

/// Writes the panels side by side at a common scale; false if `panels` is empty or writing
/// failed.
bool write_chalk_composite(const std::vector<const ChalkPanel*>& panels, const QString& path);

}  // namespace teleop::report
