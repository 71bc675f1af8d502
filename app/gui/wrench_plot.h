#pragma once
/// \file The "Wrench" plot tab: the 6-component contact wrench measured at the wrist (force and
/// torque, end-effector frame R_e) and the 3 components of the force rendered on the device
/// (device frame H_b). Same 10 s window as the main plots; value axes autoscale unless held.
#include <QWidget>

#include "teleop/engine/tick_record.h"

class QCustomPlot;
class QCPGraph;

namespace teleop::gui {

/// Three stacked plots: f_ee (N), m_ee (N m), f_h (N).
class WrenchPlot : public QWidget {
  Q_OBJECT
 public:
  explicit WrenchPlot(QWidget* parent = nullptr);
  /// Appends one (already decimated) record.
  void add(const TickRecord& r);
  /// Removes all data.
  void clear();
  /// Scrolls to [t0, t1], autoscales unless held, and redraws.
  void refresh(double t0, double t1);
  /// Keeps the value axes as they are.
  void set_hold_scale(bool hold) { hold_ = hold; }
  QCustomPlot* force_plot() const { return force_; }
  QCustomPlot* torque_plot() const { return torque_; }
  QCustomPlot* device_plot() const { return device_; }

 private:
  QCustomPlot* force_;
  QCustomPlot* torque_;
  QCustomPlot* device_;
  QCPGraph* f_[3];
  QCPGraph* m_[3];
  QCPGraph* h_[3];
  bool hold_ = false;
};

}  // namespace teleop::gui
