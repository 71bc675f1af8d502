#include "population_figures.h"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <tuple>

#include "batch_data.h"
#include "figure_style.h"
#include "plot_items.h"

namespace teleop::report {
namespace {

constexpr double kBoxWidth = 0.5;
constexpr double kJitterWidth = 0.36;  // points spread over this much of a column
constexpr double kReferenceOffset = 0.36;

/// Deterministic, evenly spread horizontal offset of the i-th point of a column (golden-ratio
/// sequence: no two points of a small column land on each other, the same batch draws the same).
double jitter(size_t i) {
  const double u = std::fmod(0.5 + 0.6180339887 * static_cast<double>(i), 1.0);
  return kJitterWidth * (u - 0.5);
}

QCPScatterStyle disc(const QColor& color, double size = 10) {
  return QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(color.darker(150), 1.2),
                         QBrush(QColor(color.red(), color.green(), color.blue(), 200)), size);
}

QCPScatterStyle reference_diamond() {
  return QCPScatterStyle(QCPScatterStyle::ssDiamond, QPen(kReferenceColor.darker(170), 1.6),
                         QBrush(kReferenceColor), 17);
}

QCPGraph* add_points(QCPAxisRect* rect, const QCPScatterStyle& style, const QString& name) {
  QCPGraph* g =
      rect->parentPlot()->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  g->setLineStyle(QCPGraph::lsNone);
  g->setScatterStyle(style);
  g->setName(name);
  return g;
}

/// A category axis with one tick per label at 0, 1, 2, ...
void category_axis(QCPAxis* x, const std::vector<QString>& labels, double font_pt = 14) {
  auto ticker = QSharedPointer<QCPAxisTickerText>::create();
  for (size_t i = 0; i < labels.size(); ++i) ticker->addTick(static_cast<double>(i), labels[i]);
  x->setTicker(ticker);
  x->setSubTicks(false);
  x->setTickLength(0, 0);
  x->setTickLabelFont(figure_font(font_pt));
  x->grid()->setVisible(false);
  x->setRange(-0.6, static_cast<double>(labels.size()) - 0.4);
}

/// [lo, hi] of `values`, widened to include 0 and padded; {0, 1} if empty.
QCPRange padded_range(const std::vector<double>& values, bool include_zero = true) {
  if (values.empty()) return {0, 1};
  double lo = *std::min_element(values.begin(), values.end());
  double hi = *std::max_element(values.begin(), values.end());
  if (include_zero) {
    lo = std::min(lo, 0.0);
    hi = std::max(hi, 0.0);
  }
  const double span = hi - lo > 1e-9 ? hi - lo : std::max(1.0, std::fabs(hi));
  return {lo - 0.05 * span, hi + 0.08 * span};
}

/// A legend in its own layout row `row`, centred, all in one line, filled with the named
/// plottables of `rects`.
void add_legend_row(QCustomPlot* plot, const std::vector<QCPAxisRect*>& rects, int row) {
  auto* line = new QCPLayoutGrid;
  plot->plotLayout()->insertRow(row);
  plot->plotLayout()->addElement(row, 0, line);
  plot->plotLayout()->setRowStretchFactor(row, 0.001);
  auto* legend = new QCPLegend;
  line->addElement(0, 0, new QCPLayoutElement(plot));  // spacers either side take the rest
  line->addElement(0, 1, legend);
  line->addElement(0, 2, new QCPLayoutElement(plot));
  legend->setLayer(QStringLiteral("legend"));
  for (int i = 0; i < plot->plottableCount(); ++i) {
    QCPAbstractPlottable* p = plot->plottable(i);
    const bool mine =
        std::find(rects.begin(), rects.end(), p->keyAxis()->axisRect()) != rects.end();
    if (mine && !p->name().isEmpty()) {
      legend->addItem(new QCPPlottableLegendItem(legend, p));
    }
  }
  style_legend(legend, 13);
  legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  legend->setWrap(std::max(1, legend->itemCount()));
  legend->setBorderPen(Qt::NoPen);
  legend->setBrush(Qt::NoBrush);
  legend->setColumnSpacing(36);
  legend->setMargins(QMargins(8, 0, 8, 2));
  legend->setMaximumSize(legend->minimumOuterSizeHint().width(), QWIDGETSIZE_MAX);
}

/// "seed N" just above and right of (x, y) in `rect`.
void add_seed_label(QCPAxisRect* rect, double x, double y, long long seed, const QColor& color) {
  auto* label = new QCPItemText(rect->parentPlot());
  label->setClipAxisRect(rect);
  label->position->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  label->position->setCoords(x, y);
  label->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
  label->setPadding(QMargins(8, 0, 0, 6));
  label->setText(QStringLiteral("seed %1").arg(seed));
  label->setFont(figure_font(11));
  label->setColor(color);
}

/// The outcome groups that occur in `panels` (success always), in kOutcomeGroups order.
std::vector<std::string> groups_present(const std::vector<StripPanel>& panels) {
  std::set<std::string> seen{"success"};
  for (const StripPanel& p : panels) {
    for (const StripColumn& c : p.columns) {
      for (const StripPoint& pt : c.points) seen.insert(outcome_group(pt.outcome));
    }
  }
  std::vector<std::string> out;
  for (const std::string& g : kOutcomeGroups) {
    if (seen.contains(g)) out.push_back(g);
  }
  return out;
}

void draw_strip_panel(QCPAxisRect* rect, const StripPanel& panel,
                      const std::vector<std::string>& groups, bool legend) {
  QCPAxis* x = rect->axis(QCPAxis::atBottom);
  QCPAxis* y = rect->axis(QCPAxis::atLeft);
  auto* box = new QCPStatisticalBox(x, y);
  box->setWidth(kBoxWidth);
  box->setPen(QPen(QColor(70, 70, 70), 1.4));
  box->setBrush(QColor(225, 225, 225, 160));
  box->setMedianPen(QPen(QColor(20, 20, 20), 3.2, Qt::SolidLine, Qt::FlatCap));
  box->setWhiskerPen(QPen(QColor(70, 70, 70), 1.2));
  box->setWhiskerBarPen(QPen(QColor(70, 70, 70), 1.4));
  box->setWhiskerWidth(0.22);
  if (legend) box->setName(QStringLiteral("box: quartiles and median; whiskers: min to max"));
  std::map<std::string, QCPGraph*> points;
  for (const std::string& g : groups) {
    points[g] =
        add_points(rect, disc(outcome_group_color(g)), legend ? outcome_group_label(g) : QString());
  }
  QCPGraph* reference = add_points(rect, reference_diamond(), QString());
  std::vector<double> all;
  std::vector<QString> labels;
  bool any_reference = false;
  for (size_t i = 0; i < panel.columns.size(); ++i) {
    const StripColumn& column = panel.columns[i];
    const double key = static_cast<double>(i);
    labels.push_back(column.label);
    std::vector<double> values;
    for (size_t k = 0; k < column.points.size(); ++k) {
      const StripPoint& p = column.points[k];
      values.push_back(p.value);
      points[outcome_group(p.outcome)]->addData(key + jitter(k), p.value);
    }
    if (const auto s = compute_stats(values)) {
      box->addData(key, s->min, s->q1, s->median, s->q3, s->max);
    }
    all.insert(all.end(), values.begin(), values.end());
    if (column.reference) {
      reference->addData(key + kReferenceOffset, *column.reference);
      all.push_back(*column.reference);
      any_reference = true;
    }
  }
  if (legend && any_reference) {
    reference->setName(QStringLiteral("paper (one human, one attempt)"));
  }
  category_axis(x, labels);
  y->setRange(padded_range(all));
  y->setLabel(panel.axis_label);
  rect->axis(QCPAxis::atTop)->setTicks(false);
}

}  // namespace

bool write_distribution_figure(const std::vector<StripPanel>& panels, const QString& title,
                               const QString& path) {
  bool any = false;
  for (const StripPanel& p : panels) {
    for (const StripColumn& c : p.columns) any = any || !c.points.empty();
  }
  if (!any) return false;
  constexpr int kHeight = 820;
  std::unique_ptr<QCustomPlot> plot(make_plot(kFigureWidth, kHeight));
  plot->plotLayout()->clear();
  plot->plotLayout()->addElement(0, 0,
                                 new QCPTextElement(plot.get(), title, figure_font(18, true)));
  auto* grid = new QCPLayoutGrid;
  plot->plotLayout()->addElement(1, 0, grid);
  const std::vector<std::string> groups = groups_present(panels);
  QCPAxisRect* first = nullptr;
  for (size_t i = 0; i < panels.size(); ++i) {
    const int col = static_cast<int>(i);
    grid->addElement(0, col,
                     new QCPTextElement(plot.get(), panels[i].title, figure_font(15, true)));
    auto* rect = new QCPAxisRect(plot.get());
    grid->addElement(1, col, rect);
    style_axis_rect(rect, 15);
    draw_strip_panel(rect, panels[i], groups, i == 0);
    if (i == 0) first = rect;
  }
  grid->setRowStretchFactor(0, 0.001);
  add_legend_row(plot.get(), {first}, 1);
  return save_plot(plot.get(), path, kFigureWidth, kHeight);
}

bool write_paired_figure(const PairedView& view, const QString& path) {
  if (view.points.empty()) return false;
  constexpr int kHeight = 820;
  std::unique_ptr<QCustomPlot> plot(make_plot(kFigureWidth, kHeight));
  int below = 0;
  std::vector<double> all;
  for (const PairedPoint& p : view.points) {
    below += p.right < p.left;
    all.push_back(p.left);
    all.push_back(p.right);
  }
  const int n = static_cast<int>(view.points.size());
  QCPAxisRect *slope = nullptr, *scatter = nullptr;
  std::tie(slope, scatter) = two_panel_layout(
      plot.get(), QStringLiteral("Per operator: %1 in %2 vs %3 — %2 below %3 for %4 of %5 "
                                 "operators")
                      .arg(view.metric_name, view.right_label, view.left_label)
                      .arg(below)
                      .arg(n));
  const QCPRange range = padded_range(all);
  const QColor down(0x00, 0x72, 0xB2), up(kReferenceColor);
  // Left: one line per operator, left scenario to right scenario.
  QCPGraph* down_entry = nullptr;
  QCPGraph* up_entry = nullptr;
  for (const PairedPoint& p : view.points) {
    const bool is_below = p.right < p.left;
    const QColor c = is_below ? down : up;
    QCPGraph* g = plot->addGraph(slope->axis(QCPAxis::atBottom), slope->axis(QCPAxis::atLeft));
    g->setData(QVector<double>{0, 1}, QVector<double>{p.left, p.right});
    g->setPen(QPen(QColor(c.red(), c.green(), c.blue(), 150), 1.8));
    g->setScatterStyle(disc(c, 9));
    g->setName(QString());  // addGraph names every graph
    if (!is_below) add_seed_label(slope, 1, p.right, p.seed, up.darker(130));
    QCPGraph*& entry = is_below ? down_entry : up_entry;
    if (!entry) {
      entry = g;
      g->setName(is_below
                     ? QStringLiteral("%1 below %2").arg(view.right_label, view.left_label)
                     : QStringLiteral("%1 not below %2").arg(view.right_label, view.left_label));
    }
  }
  category_axis(slope->axis(QCPAxis::atBottom), {view.left_label, view.right_label}, 15);
  slope->axis(QCPAxis::atBottom)->setRange(-0.3, 1.3);
  slope->axis(QCPAxis::atLeft)->setRange(range);
  slope->axis(QCPAxis::atLeft)->setLabel(view.metric_label);
  slope->axis(QCPAxis::atTop)->setTicks(false);
  slope->axis(QCPAxis::atBottom)->setLabel(QStringLiteral("a line per operator"));
  // Right: right vs left, the diagonal, the operators above it labelled by seed.
  QCPGraph* diagonal =
      plot->addGraph(scatter->axis(QCPAxis::atBottom), scatter->axis(QCPAxis::atLeft));
  diagonal->setData(QVector<double>{range.lower, range.upper},
                    QVector<double>{range.lower, range.upper});
  diagonal->setPen(QPen(QColor(90, 90, 90), 1.4, Qt::DashLine));
  diagonal->setName(QStringLiteral("%1 = %2 (dashed); shaded: %1 below %2")
                        .arg(view.right_label, view.left_label));
  QCPGraph* floor =
      plot->addGraph(scatter->axis(QCPAxis::atBottom), scatter->axis(QCPAxis::atLeft));
  floor->setData(QVector<double>{range.lower, range.upper},
                 QVector<double>{range.lower, range.lower});
  floor->setPen(Qt::NoPen);
  floor->setName(QString());
  diagonal->setBrush(QColor(0x00, 0x72, 0xB2, 22));
  diagonal->setChannelFillGraph(floor);
  for (const bool is_below : {true, false}) {
    QCPGraph* g = add_points(scatter, disc(is_below ? down : up, 11), QString());
    for (const PairedPoint& p : view.points) {
      if ((p.right < p.left) != is_below) continue;
      g->addData(p.left, p.right);
      if (is_below) continue;
      add_seed_label(scatter, p.left, p.right, p.seed, up.darker(130));
    }
  }
  for (QCPAxis* a : {scatter->axis(QCPAxis::atBottom), scatter->axis(QCPAxis::atLeft)}) {
    a->setRange(range);
  }
  scatter->axis(QCPAxis::atBottom)
      ->setLabel(view.left_label + QStringLiteral(": ") + view.metric_label);
  scatter->axis(QCPAxis::atLeft)
      ->setLabel(view.right_label + QStringLiteral(": ") + view.metric_label);
  add_legend_row(plot.get(), {slope, scatter}, 1);
  return save_plot(plot.get(), path, kFigureWidth, kHeight);
}

bool write_outcome_figure(const std::vector<OutcomeColumn>& columns, const QString& path) {
  int total = 0;
  for (const OutcomeColumn& c : columns) {
    for (const auto& [group, count] : c.counts) total += count;
  }
  if (total == 0) return false;
  constexpr int kHeight = 640;
  std::unique_ptr<QCustomPlot> plot(make_plot(kFigureWidth, kHeight));
  QCPAxisRect* rect = plot->axisRect();
  style_axis_rect(rect, 15);
  QCPAxis* x = rect->axis(QCPAxis::atBottom);
  QCPAxis* y = rect->axis(QCPAxis::atLeft);
  std::vector<QString> labels;
  std::vector<double> stack_top(columns.size(), 0.0);
  QCPBars* below = nullptr;
  for (const std::string& group : kOutcomeGroups) {
    auto* bars = new QCPBars(x, y);
    bars->setWidth(0.55);
    const QColor color = outcome_group_color(group);
    bars->setPen(QPen(color.darker(140), 1.2));
    bars->setBrush(color);
    bars->setName(outcome_group_label(group));
    bars->setStackingGap(0);
    if (below) bars->moveAbove(below);
    for (size_t i = 0; i < columns.size(); ++i) {
      const auto it = columns[i].counts.find(group);
      const int count = it == columns[i].counts.end() ? 0 : it->second;
      if (count > 0) {
        bars->addData(static_cast<double>(i), count);  // none: no zero-height outline
        auto* label = new QCPItemText(plot.get());
        label->position->setAxes(x, y);
        label->position->setCoords(static_cast<double>(i), stack_top[i] + count / 2.0);
        label->setText(QString::number(count));
        label->setFont(figure_font(13, true));
        label->setColor(group == "safety_stop" || group == "other" ? QColor(30, 30, 30)
                                                                   : Qt::white);
      }
      stack_top[i] += count;
    }
    below = bars;
  }
  for (const OutcomeColumn& c : columns) labels.push_back(c.label);
  category_axis(x, labels);
  y->setRange(0, *std::max_element(stack_top.begin(), stack_top.end()) * 1.08);
  auto integers = QSharedPointer<QCPAxisTickerFixed>::create();
  integers->setTickStep(1);
  integers->setScaleStrategy(QCPAxisTickerFixed::ssMultiples);
  y->setTicker(integers);
  y->setSubTicks(false);
  y->setLabel(QStringLiteral("trials"));
  rect->axis(QCPAxis::atTop)->setTicks(false);
  plot->legend->setVisible(false);
  add_title(plot.get(), QStringLiteral("Outcomes per scenario"));
  add_legend_row(plot.get(), {rect}, 1);
  return save_plot(plot.get(), path, kFigureWidth, kHeight);
}

}  // namespace teleop::report
