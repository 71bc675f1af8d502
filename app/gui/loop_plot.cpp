#include "loop_plot.h"

#include <qcustomplot.h>

#include <QLabel>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <vector>

#include "loop_runner.h"

namespace teleop::gui {

namespace {
constexpr size_t kMaxSamples = 20000;
constexpr double kBin = 0.5;  // s of sim time per overrun bar
constexpr int kHistBins = 60;
}  // namespace

LoopPlot::LoopPlot(QWidget* parent) : QWidget(parent) {
  hist_ = new QCustomPlot(this);
  hist_->setObjectName(QStringLiteral("loopHistogram"));
  hist_->xAxis->setLabel(tr("loop period (us)"));
  hist_->yAxis->setLabel(tr("ticks"));
  hist_->yAxis->setScaleType(QCPAxis::stLogarithmic);
  hist_->yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
  bars_ = new QCPBars(hist_->xAxis, hist_->yAxis);
  bars_->setPen(Qt::NoPen);
  bars_->setBrush(QColor(30, 90, 200, 180));
  bars_->setBaseValue(0.5);  // visible on the log axis
  over_ = new QCustomPlot(this);
  over_->setObjectName(QStringLiteral("overrunPlot"));
  over_->xAxis->setLabel(tr("t (s)"));
  over_->yAxis->setLabel(tr("overruns / 0.5 s"));
  over_bars_ = new QCPBars(over_->xAxis, over_->yAxis);
  over_bars_->setPen(Qt::NoPen);
  over_bars_->setBrush(QColor(200, 40, 40));
  over_bars_->setWidth(kBin);
  for (QCustomPlot* p : {hist_, over_}) p->setMinimumHeight(120);
  summary_ = new QLabel(tr("Loop statistics appear while the run is running (Space)."), this);
  summary_->setObjectName(QStringLiteral("loopSummary"));
  summary_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(summary_);
  layout->addWidget(hist_, 3);
  layout->addWidget(over_, 2);
}

void LoopPlot::add(const LoopSample& s) {
  periods_.push_back(s.period_us);
  if (periods_.size() > kMaxSamples) periods_.pop_front();
  const double bin = std::floor(s.t / kBin) * kBin;
  if (overruns_.empty() || overruns_.back().first < bin - 1e-9) overruns_.push_back({bin, 0});
  if (s.overrun) {
    ++overruns_.back().second;
    ++total_overruns_;
  }
  while (overruns_.size() > 2 * kMaxSamples / 1000) overruns_.pop_front();
  dirty_ = true;
}

void LoopPlot::clear() {
  periods_.clear();
  overruns_.clear();
  total_overruns_ = 0;
  bars_->data()->clear();
  over_bars_->data()->clear();
  dirty_ = true;
}

QString LoopPlot::summary() const {
  if (periods_.empty()) return tr("no loop samples yet (the loop is paused)");
  std::vector<float> v(periods_.begin(), periods_.end());
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (float x : v) sum += x;
  const float p99 = v[std::min(v.size() - 1, static_cast<size_t>(0.99 * v.size()))];
  return tr("last %1 ticks: mean %2 us, p99 %3 us, max %4 us · overruns %5 (since start or reset)")
      .arg(v.size())
      .arg(sum / v.size(), 0, 'f', 1)
      .arg(p99, 0, 'f', 1)
      .arg(v.back(), 0, 'f', 1)
      .arg(total_overruns_);
}

void LoopPlot::refresh() {
  if (!dirty_) return;
  dirty_ = false;
  summary_->setText(summary());
  bars_->data()->clear();
  over_bars_->data()->clear();
  if (!periods_.empty()) {
    const auto [lo_it, hi_it] = std::minmax_element(periods_.begin(), periods_.end());
    const double lo = std::floor(*lo_it), hi = std::ceil(*hi_it) + 1.0;
    const double w = std::max(1.0, (hi - lo) / kHistBins);
    std::vector<int> counts(static_cast<size_t>(std::ceil((hi - lo) / w)) + 1, 0);
    for (float x : periods_) ++counts[static_cast<size_t>((x - lo) / w)];
    bars_->setWidth(w);
    for (size_t i = 0; i < counts.size(); ++i)
      if (counts[i] > 0) bars_->addData(lo + (i + 0.5) * w, counts[i]);
    hist_->xAxis->setRange(lo - w, hi + w);
    const int peak = *std::max_element(counts.begin(), counts.end());
    hist_->yAxis->setRange(0.5, std::max(10.0, peak * 2.0));
  }
  int max_over = 1;
  for (const auto& [t, n] : overruns_) {
    over_bars_->addData(t + kBin / 2, n);
    max_over = std::max(max_over, n);
  }
  if (!overruns_.empty())
    over_->xAxis->setRange(overruns_.front().first, overruns_.back().first + kBin);
  over_->yAxis->setRange(0, max_over * 1.2);
  hist_->replot(QCustomPlot::rpQueuedRefresh);
  over_->replot(QCustomPlot::rpQueuedRefresh);
}

}  // namespace teleop::gui
