#include "figure_style.h"

#include <qcustomplot.h>

#include <functional>

namespace teleop::report {

char scenario_letter(const std::string& stem) {
  if (stem.empty()) return 0;
  const char c = stem[0];
  if ((c == 'A' || c == 'B' || c == 'C' || c == 'D') && (stem.size() == 1 || stem[1] == '-'))
    return c;
  return 0;
}

std::optional<PaperValues> paper_values(const std::string& stem) {
  switch (scenario_letter(stem)) {
    case 'A':
      return PaperValues{48.32, 80.40, 3};
    case 'B':
      return PaperValues{54.88, 137.21, 2};
    case 'C':
      return PaperValues{1.40, 14.22, 1};
    default:
      return std::nullopt;
  }
}

QString scenario_label(const std::string& stem) {
  QString s = QString::fromStdString(stem);
  if (scenario_letter(stem) && s.size() > 2) {
    return s.left(1) + QStringLiteral(" · ") + s.mid(2).replace('-', ' ');
  }
  return s.replace('-', ' ');
}

QColor scenario_color(const std::string& stem) {
  switch (scenario_letter(stem)) {
    case 'A':
      return QColor(0xD5, 0x5E, 0x00);  // vermillion
    case 'B':
      return QColor(0x00, 0x72, 0xB2);  // blue
    case 'C':
      return QColor(0x00, 0x9E, 0x73);  // bluish green
    case 'D':
      return QColor(0xCC, 0x79, 0xA7);  // reddish purple (scenario D, beyond the paper)
    default:
      break;
  }
  if (stem == "freehand") return QColor(0x44, 0x44, 0x44);
  static const QColor extra[] = {QColor(0xCC, 0x79, 0xA7), QColor(0xE6, 0x9F, 0x00),
                                 QColor(0x56, 0xB4, 0xE9), QColor(0x88, 0x66, 0x33)};
  return extra[std::hash<std::string>{}(stem) % 4];
}

QString scenario_tick_label(const std::string& stem) {
  const QStringList parts = scenario_label(stem).split(QStringLiteral(" · "));
  QStringList lines{parts.front()};
  if (parts.size() > 1) {
    QString line;
    for (const QString& word : parts.back().split(' ')) {
      if (!line.isEmpty() && line.size() + word.size() >= 17) {
        lines << line;
        line.clear();
      }
      line += (line.isEmpty() ? QString() : QStringLiteral(" ")) + word;
    }
    lines << line;
  }
  return lines.join('\n');
}

std::string outcome_group(const std::string& outcome) {
  if (outcome == "success" || outcome == "safety_stop" || outcome == "chalk_broken") {
    return outcome;
  }
  return "other";
}

QString outcome_group_label(const std::string& group) {
  if (group == "safety_stop") return QStringLiteral("safety stop");
  if (group == "chalk_broken") return QStringLiteral("chalk broken");
  if (group == "other") return QStringLiteral("interrupted or error");
  return QString::fromStdString(group);
}

QColor outcome_group_color(const std::string& group) {
  if (group == "success") return QColor(0x00, 0x72, 0xB2);       // blue
  if (group == "safety_stop") return QColor(0xE6, 0x9F, 0x00);   // orange
  if (group == "chalk_broken") return QColor(0xCC, 0x79, 0xA7);  // reddish purple
  return QColor(0x99, 0x99, 0x99);
}

QFont figure_font(double point_size, bool bold) {
  QFont font(QStringLiteral("DejaVu Sans"));
  font.setPointSizeF(point_size);
  font.setBold(bold);
  return font;
}

std::pair<QCPAxisRect*, QCPAxisRect*> two_panel_layout(QCustomPlot* plot, const QString& title) {
  plot->plotLayout()->clear();
  plot->plotLayout()->addElement(0, 0, new QCPTextElement(plot, title, figure_font(18, true)));
  auto* panels = new QCPLayoutGrid;
  plot->plotLayout()->addElement(1, 0, panels);
  auto* left = new QCPAxisRect(plot);
  auto* right = new QCPAxisRect(plot);
  panels->addElement(0, 0, left);
  panels->addElement(0, 1, right);
  style_axis_rect(left, 15);
  style_axis_rect(right, 15);
  return {left, right};
}

void style_axis_rect(QCPAxisRect* rect, double font_pt) {
  rect->setupFullAxesBox(true);
  const QPen axis_pen(QColor(30, 30, 30), 1.4);
  const QPen grid_pen(QColor(200, 200, 200), 1, Qt::DotLine);
  for (QCPAxis* axis : rect->axes()) {
    axis->setBasePen(axis_pen);
    axis->setTickPen(axis_pen);
    axis->setSubTickPen(QPen(QColor(30, 30, 30), 1));
    axis->setTickLengthIn(8);
    axis->setTickLengthOut(0);
    axis->setSubTickLengthIn(4);
    axis->setSubTickLengthOut(0);
    axis->setTickLabelFont(figure_font(font_pt - 1));
    axis->setLabelFont(figure_font(font_pt));
    axis->setTickLabelColor(QColor(30, 30, 30));
    axis->grid()->setPen(grid_pen);
    axis->grid()->setZeroLinePen(QPen(QColor(150, 150, 150), 1));
    axis->setLabelPadding(8);
  }
  rect->axis(QCPAxis::atTop)->grid()->setVisible(false);
  rect->axis(QCPAxis::atRight)->grid()->setVisible(false);
}

void style_legend(QCPLegend* legend, double font_pt) {
  legend->setVisible(true);
  legend->setFont(figure_font(font_pt));
  legend->setBrush(QColor(255, 255, 255, 230));
  legend->setBorderPen(QPen(QColor(160, 160, 160), 1));
  legend->setRowSpacing(2);
  legend->setIconSize(36, 14);
}

void place_legend_above(QCustomPlot* plot, bool below_title, int columns) {
  QCPLegend* legend = plot->legend;
  QCPAxisRect* rect = plot->axisRect();
  rect->insetLayout()->take(legend);
  rect->insetLayout()->simplify();
  const int row = below_title ? 1 : 0;
  plot->plotLayout()->insertRow(row);
  plot->plotLayout()->addElement(row, 0, legend);
  legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  legend->setWrap(columns);
  legend->setBorderPen(Qt::NoPen);
  legend->setBrush(Qt::NoBrush);
  legend->setColumnSpacing(28);
  legend->setMargins(QMargins(8, 0, 8, 2));
  plot->plotLayout()->setRowStretchFactor(row, 0.001);
}

QCustomPlot* make_plot(int width, int height) {
  auto* plot = new QCustomPlot;
  plot->resize(width, height);
  plot->setBackground(Qt::white);
  plot->setAntialiasedElements(QCP::aeAll);
  plot->setNoAntialiasingOnDrag(false);
  return plot;
}

bool save_plot(QCustomPlot* plot, const QString& path, int width, int height) {
  plot->replot(QCustomPlot::rpImmediateRefresh);
  return plot->savePng(path, width, height, 1.0, kPngQuality);
}

}  // namespace teleop::report
