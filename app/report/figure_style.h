#pragma once
/// \file The look shared by every figure: fonts, the scenario palette, axis styling, the paper's
/// reference values, and PNG output. All figures are drawn at a fixed pixel size.
#include <QColor>
#include <QFont>
#include <QString>
#include <optional>
#include <string>
#include <utility>
#include <vector>

class QCustomPlot;
class QCPAxisRect;
class QCPLegend;

namespace teleop::report {

/// Default figure size (px).
inline constexpr int kFigureWidth = 1600;
inline constexpr int kFigureHeight = 900;

/// The paper's freehand (human) board-normal force figures (N).
inline constexpr double kPaperHumanMeanN = -7.25;
inline constexpr double kPaperHumanPeakN = -12.16;
/// The Touch-class device's peak force, drawn as the limit line of the rendered force (N).
inline constexpr double kDeviceForceLimitN = 3.3;

/// The paper's table for one scenario (Pagliara et al., Experiments).
struct PaperValues {
  double md_N = 0;          ///< mean deviation MD (N)
  double delta_fmax_N = 0;  ///< peak deviation Δf̄ (N)
  int attempts = 0;         ///< attempts needed before a success
};

/// The scenario letter: 'A', 'B', 'C' or 'D' (issue #20, beyond the paper) for stems starting
/// "A-", "B-", "C-", "D-" (or equal to the letter), else 0.
char scenario_letter(const std::string& stem);
/// The paper's values for stems A/B/C, else nullopt.
std::optional<PaperValues> paper_values(const std::string& stem);
/// A short human label: "A · measured feedback" for "A-measured-feedback", "freehand" as is.
QString scenario_label(const std::string& stem);
/// The scenario's colour (colour-blind-safe palette; A/B/C/freehand fixed, others by hash).
QColor scenario_color(const std::string& stem);

/// A scenario label for a category axis, on up to three short lines ("C", "virtual feedback",
/// "saturation").
QString scenario_tick_label(const std::string& stem);

/// The outcome groups the population figures colour by: success, safety_stop, chalk_broken,
/// other (interrupted or error), in that order.
inline const std::vector<std::string> kOutcomeGroups = {"success", "safety_stop", "chalk_broken",
                                                        "other"};
/// The group of a trial outcome (one of kOutcomeGroups).
std::string outcome_group(const std::string& outcome);
/// The legend text of an outcome group: "success", "safety stop", "chalk broken", ...
QString outcome_group_label(const std::string& group);
/// The colour of an outcome group (colour-blind-safe; distinct from the reference red).
QColor outcome_group_color(const std::string& group);
/// The colour of the paper's (reference) marks in the population figures.
inline const QColor kReferenceColor(0xD0, 0x10, 0x10);

/// The figure font at `point_size` (DejaVu Sans where installed).
QFont figure_font(double point_size, bool bold = false);
/// Styles an axis rect like a journal figure: white, boxed, light dotted grid, inward ticks,
/// labelled bottom/left axes at `font_pt`.
void style_axis_rect(QCPAxisRect* rect, double font_pt = 15);
/// Clears `plot`'s layout and lays out `title` (bold, 18 pt) above two side-by-side axis rects
/// styled with style_axis_rect(); returns {left, right}.
std::pair<QCPAxisRect*, QCPAxisRect*> two_panel_layout(QCustomPlot* plot, const QString& title);
/// Styles a legend: white, thin grey frame, figure font.
void style_legend(QCPLegend* legend, double font_pt = 14);
/// Moves the plot's legend out of the axis rect into a borderless row above it (below a title
/// in row 0 if `below_title`), laid out horizontally in up to `columns` columns.
void place_legend_above(QCustomPlot* plot, bool below_title, int columns = 3);
/// Creates an unparented QCustomPlot with a white background, sized for `width` x `height`.
QCustomPlot* make_plot(int width = kFigureWidth, int height = kFigureHeight);
/// Qt's PNG "quality" of every figure file: 80 selects zlib level 1 instead of the default 6.
/// The pixels are the same, the files ~25 % larger, and the report needs ~1/3 less CPU (zlib was
/// 40 % of it; issue 21).
inline constexpr int kPngQuality = 80;
/// Renders `plot` to a PNG at `path`; false if writing failed.
bool save_plot(QCustomPlot* plot, const QString& path, int width = kFigureWidth,
               int height = kFigureHeight);

}  // namespace teleop::report
