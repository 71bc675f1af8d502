#include "plot_items.h"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

#include "figure_style.h"

namespace teleop::report {
namespace {

void bind(QCPItemPosition* p, QCPAxisRect* rect) {
  p->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
}

}  // namespace

QCPGraph* add_curve(QCustomPlot* plot, QCPAxisRect* rect, const std::vector<double>& t,
                    const std::vector<double>& values, const QPen& pen, const QString& name) {
  QCPGraph* graph = plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  const size_t n = std::min(t.size(), values.size());
  QVector<double> keys, vals;
  keys.reserve(static_cast<qsizetype>(n));
  vals.reserve(static_cast<qsizetype>(n));
  for (size_t i = 0; i < n; ++i) {
    keys.push_back(t[i]);
    vals.push_back(std::isfinite(values[i]) ? values[i] : qQNaN());
  }
  graph->setData(keys, vals, true);
  graph->setPen(pen);
  graph->setAdaptiveSampling(true);
  graph->setName(name);
  if (name.isEmpty()) graph->removeFromLegend();
  return graph;
}

void shade_intervals(QCustomPlot* plot, QCPAxisRect* rect, const std::vector<Interval>& intervals,
                     double y_lo, double y_hi, const QColor& color) {
  for (const Interval& iv : intervals) {
    auto* box = new QCPItemRect(plot);
    box->setClipAxisRect(rect);
    bind(box->topLeft, rect);
    bind(box->bottomRight, rect);
    box->topLeft->setCoords(iv.begin, y_hi);
    box->bottomRight->setCoords(std::max(iv.end, iv.begin + 0.002), y_lo);
    box->setPen(Qt::NoPen);
    box->setBrush(color);
    box->setLayer(QStringLiteral("background"));
  }
}

void shade_band(QCustomPlot* plot, QCPAxisRect* rect, double a, double b, const QColor& color) {
  auto* band = new QCPItemRect(plot);
  band->setClipAxisRect(rect);
  bind(band->topLeft, rect);
  bind(band->bottomRight, rect);
  band->topLeft->setCoords(-1e9, std::max(a, b));
  band->bottomRight->setCoords(1e9, std::min(a, b));
  band->setPen(Qt::NoPen);
  band->setBrush(color);
  band->setLayer(QStringLiteral("background"));
}

void add_reference_line(QCustomPlot* plot, QCPAxisRect* rect, double value, const QPen& pen,
                        const QString& text, bool label_above) {
  auto* line = new QCPItemStraightLine(plot);
  line->setClipAxisRect(rect);
  bind(line->point1, rect);
  bind(line->point2, rect);
  line->point1->setCoords(0, value);
  line->point2->setCoords(1, value);
  line->setPen(pen);
  if (text.isEmpty()) return;
  auto* label = new QCPItemText(plot);
  label->setClipAxisRect(rect);
  label->position->setTypeX(QCPItemPosition::ptAxisRectRatio);
  label->position->setTypeY(QCPItemPosition::ptPlotCoords);
  label->position->setAxisRect(rect);
  label->position->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  label->position->setCoords(0.99, value);
  label->setPositionAlignment(Qt::AlignRight | (label_above ? Qt::AlignBottom : Qt::AlignTop));
  label->setText(text);
  label->setFont(figure_font(12));
  label->setColor(pen.color().darker(120));
  label->setBrush(QColor(255, 255, 255, 200));
  label->setPadding(QMargins(3, 1, 3, 1));
}

void add_legend_entry(QCustomPlot* plot, QCPAxisRect* rect, const QString& name, const QPen& pen,
                      const QBrush& brush) {
  QCPGraph* g = plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  g->setName(name);
  g->setPen(pen);
  g->setBrush(brush);
}

void add_panel_tag(QCustomPlot* plot, QCPAxisRect* rect, const QString& text, const QColor& color) {
  auto* tag = new QCPItemText(plot);
  tag->setClipAxisRect(rect);
  tag->position->setType(QCPItemPosition::ptAxisRectRatio);
  tag->position->setAxisRect(rect);
  tag->position->setCoords(0.008, 0.04);
  tag->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
  tag->setText(text);
  tag->setFont(figure_font(14, true));
  tag->setColor(color);
  tag->setBrush(QColor(255, 255, 255, 170));
  tag->setPadding(QMargins(4, 2, 4, 2));
}

void add_title(QCustomPlot* plot, const QString& text, double point_size) {
  plot->plotLayout()->insertRow(0);
  plot->plotLayout()->addElement(0, 0,
                                 new QCPTextElement(plot, text, figure_font(point_size, true)));
}

}  // namespace teleop::report
