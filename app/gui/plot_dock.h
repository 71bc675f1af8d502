#pragma once
/// \file Live plots (QCustomPlot): board-normal contact force with the freehand reference band,
/// rendered device force, p_h / p_d / p_c on the normal axis, saturation shading, and with
/// time-domain passivity on the observer and dissipated energies; a "Wrench" tab (6-component
/// contact wrench and rendered device force) and a "Loop" tab (period histogram, overruns over
/// time). 10 s rolling window repainted at 30 Hz; the value axes autoscale to what is visible
/// (the freehand band stays in view) unless "Hold scale" is on; pause, PNG and CSV export.
#include <QWidget>
#include <deque>

#include "teleop/engine/tick_record.h"

class QCustomPlot;
class QCPGraph;
class QCheckBox;
class QPushButton;
class QTabWidget;

namespace teleop::gui {

class WrenchPlot;
class LoopPlot;
struct LoopSample;

/// The plots widget (put in a dock by the main window).
class PlotPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PlotPanel(QWidget* parent = nullptr);

  /// Sets the contact-force axis of f_ee (0 x, 1 y, 2 z, the scenario's metrics.axis), the board
  /// normal and point in R_b (positions are plotted as signed distance from the board), the same
  /// normal in the device frame (for f_h) and the freehand reference figures (N).
  void configure(int axis, const V3& normal, const V3& point, const V3& device_normal,
                 double human_mean, double human_peak);
  /// Shows the energy plot (observer and dissipated energies) when passivity is on; the remote
  /// observer is drawn divided by `power_scale` (kappa) so both sides share the master's units.
  void set_passivity(bool on, double power_scale = 1.0);
  /// Removes all data.
  void clear();
  /// Appends one record (cheap; decimated to 500 Hz for drawing).
  void add(const TickRecord& r);
  /// Appends one measured loop period (the "Loop" tab).
  void add_period(const LoopSample& s);
  /// Holds the value axes where they are (true) or autoscales them to the visible data.
  void set_hold_scale(bool hold);
  bool hold_scale() const { return hold_; }
  /// The force and position value-axis ranges as shown (lower, upper).
  std::pair<double, double> force_range() const;
  std::pair<double, double> position_range() const;
  WrenchPlot* wrench() const { return wrench_; }
  LoopPlot* loop() const { return loop_; }
  /// The tabs: "Force & position", "Wrench", "Loop".
  QTabWidget* tabs() const { return tabs_; }
  /// Redraws if new data arrived and not paused (driven by a 30 Hz timer).
  void refresh();
  /// Points currently held in the force graph.
  int point_count() const;
  /// Time of the last record added (s): the right edge of the window.
  double last_time() const { return last_t_; }
  /// Mean time of the last replots (ms).
  double mean_replot_ms() const { return replot_ms_; }
  /// Writes the visible window as CSV / PNG; false on I/O failure.
  bool export_csv(const QString& path) const;
  bool export_png(const QString& path);
  QCustomPlot* force_plot() const { return force_; }
  /// The energy plot (hidden unless set_passivity(true)).
  QCustomPlot* energy_plot() const { return energy_; }

 public slots:
  void set_paused(bool paused);

 private:
  QCustomPlot* force_;
  QCustomPlot* pos_;
  QCPGraph* f_contact_;
  QCPGraph* f_device_;
  QCPGraph* sat_force_;
  QCPGraph* sat_pos_;
  QCPGraph* p_h_;
  QCPGraph* p_d_;
  QCPGraph* p_c_;
  QCustomPlot* energy_;
  QCPGraph* e_obs_;
  QCPGraph* e_diss_;
  QCPGraph* e_obs_remote_;
  bool passivity_ = false;
  double kappa_ = 1.0;
  QPushButton* pause_;
  QCheckBox* hold_box_;
  QTabWidget* tabs_;
  WrenchPlot* wrench_;
  LoopPlot* loop_;
  bool hold_ = false;
  double band_lo_ = -12.16, band_hi_ = -7.25;
  void autoscale();
  std::deque<TickRecord> history_;  // last ~10 s at full rate, for CSV
  int axis_ = 2;
  V3 normal_{0, 0, 1}, point_{0, 0, 0}, device_normal_{0, 0, 1};
  double along(const V3& p) const;
  double device_force(const V3& f) const;
  bool paused_ = false;
  bool dirty_ = false;
  double last_t_ = 0.0;
  double last_sat_ = 0.0;
  double replot_ms_ = 0.0;
  void apply_band(double mean, double peak);
};

}  // namespace teleop::gui
