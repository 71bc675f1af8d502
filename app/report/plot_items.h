#pragma once
/// \file Small QCustomPlot building blocks shared by the time-series figures: curves from
/// std::vector columns, shaded time intervals, labelled horizontal reference lines, panel tags
/// and titles.
#include <QBrush>
#include <QPen>
#include <QString>
#include <vector>

#include "trial_data.h"

class QCustomPlot;
class QCPAxisRect;
class QCPGraph;

namespace teleop::report {

/// Adds a graph of `values` over `t` to `rect` (non-finite values leave gaps).
QCPGraph* add_curve(QCustomPlot* plot, QCPAxisRect* rect, const std::vector<double>& t,
                    const std::vector<double>& values, const QPen& pen, const QString& name);
/// Shades each interval over the full height [y_lo, y_hi] of `rect` (below the curves).
void shade_intervals(QCustomPlot* plot, QCPAxisRect* rect, const std::vector<Interval>& intervals,
                     double y_lo, double y_hi, const QColor& color);
/// Shades the horizontal band between y = a and y = b across `rect`.
void shade_band(QCustomPlot* plot, QCPAxisRect* rect, double a, double b, const QColor& color);
/// Draws the horizontal line y = `value` with `text` at its right end (above or below it).
void add_reference_line(QCustomPlot* plot, QCPAxisRect* rect, double value, const QPen& pen,
                        const QString& text, bool label_above);
/// A legend-only entry (no data) drawn with `pen` and `brush`.
void add_legend_entry(QCustomPlot* plot, QCPAxisRect* rect, const QString& name, const QPen& pen,
                      const QBrush& brush);
/// A bold label in the upper-left corner of `rect`.
void add_panel_tag(QCustomPlot* plot, QCPAxisRect* rect, const QString& text, const QColor& color);
/// Inserts a bold title row at the top of the plot layout.
void add_title(QCustomPlot* plot, const QString& text, double point_size = 18);

}  // namespace teleop::report
