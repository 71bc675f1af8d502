#include "plot_style.h"

#include <qcustomplot.h>

namespace teleop::gui {

void style_time_plot(QCustomPlot* p, const QString& ylabel, int min_height) {
  p->yAxis->setLabel(ylabel);
  p->xAxis->setLabel(QStringLiteral("t (s)"));
  p->legend->setVisible(true);
  p->legend->setFont(QFont(p->font().family(), 8));
  p->legend->setBorderPen(Qt::NoPen);
  p->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  p->legend->setWrap(2);
  p->plotLayout()->addElement(1, 0, p->legend);  // takes it out of the axis rect's inset layout
  p->plotLayout()->setRowStretchFactor(1, 0.001);
  p->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  p->axisRect()->setRangeZoom(Qt::Vertical | Qt::Horizontal);
  p->setNoAntialiasingOnDrag(true);
  p->setNotAntialiasedElements(QCP::aePlottables);
  p->setMinimumHeight(min_height);
}

}  // namespace teleop::gui
