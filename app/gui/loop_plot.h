#pragma once
/// \file The "Loop" plot tab: a histogram of the measured loop periods (real-time running) with
/// the nominal period, mean, p99 and max, and the overruns over time (count per 0.5 s of sim
/// time). Statistics cover the last 20 000 ticks.
#include <QWidget>
#include <deque>

class QCustomPlot;
class QCPBars;
class QLabel;

namespace teleop::gui {

struct LoopSample;

/// Loop-period statistics and plots.
class LoopPlot : public QWidget {
  Q_OBJECT
 public:
  explicit LoopPlot(QWidget* parent = nullptr);
  /// Appends one measured period.
  void add(const LoopSample& s);
  /// Removes all samples.
  void clear();
  /// Rebuilds the histogram and the overrun plot (cheap: at most 20 000 samples).
  void refresh();
  /// Samples held.
  int sample_count() const { return static_cast<int>(periods_.size()); }
  /// The summary line ("mean 1000.2 us, p99 ..., max ..., overruns N").
  QString summary() const;
  QCustomPlot* histogram() const { return hist_; }
  QCustomPlot* overrun_plot() const { return over_; }

 private:
  QCustomPlot* hist_;
  QCustomPlot* over_;
  QCPBars* bars_;
  QCPBars* over_bars_;
  QLabel* summary_;
  std::deque<float> periods_;
  std::deque<std::pair<double, int>> overruns_;  // (bin start t, count)
  long long total_overruns_ = 0;
  bool dirty_ = false;
};

}  // namespace teleop::gui
