#pragma once
/// \file The look of the GUI's time plots, in one place: axis labels, the legend and the mouse.
#include <QString>

class QCustomPlot;

namespace teleop::gui {

/// Labels the axes (x is time), turns on drag and zoom, and puts the legend in a row under the
/// axis rect, its entries side by side, so that it never hides data (the contact force's peaks
/// are at the bottom of the force plot, where an inset legend sat).
void style_time_plot(QCustomPlot* p, const QString& ylabel, int min_height);

}  // namespace teleop::gui
