#include "episode_timeline.h"

#include <QDateTime>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QTimer>
#include <QToolButton>
#include <algorithm>

#include "plot_dock.h"
#include "scene_view.h"

namespace teleop::gui {

namespace {
constexpr double kPlotWindowS = 10.0;  // as the live plots
}

EpisodeTimeline::EpisodeTimeline(SceneView* scene, PlotPanel* plots, QWidget* parent)
    : QWidget(parent), scene_(scene), plots_(plots) {
  setObjectName(QStringLiteral("episodeTimeline"));
  auto* h = new QHBoxLayout(this);
  h->setContentsMargins(6, 3, 6, 3);
  name_ = new QLabel(this);
  play_ = new QToolButton(this);
  play_->setObjectName(QStringLiteral("episodePlay"));
  play_->setText(tr("▶ Play"));
  play_->setCheckable(true);
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName(QStringLiteral("episodeSlider"));
  time_ = new QLabel(this);
  time_->setMinimumWidth(150);
  auto* close = new QToolButton(this);
  close->setText(tr("Close episode"));
  h->addWidget(name_);
  h->addWidget(play_);
  h->addWidget(slider_, 1);
  h->addWidget(time_);
  h->addWidget(close);
  timer_ = new QTimer(this);
  timer_->setInterval(33);
  connect(timer_, &QTimer::timeout, this, &EpisodeTimeline::advance);
  connect(play_, &QToolButton::toggled, this, &EpisodeTimeline::set_playing);
  connect(slider_, &QSlider::valueChanged, this,
          [this](int v) { show_index(static_cast<size_t>(std::max(0, v))); });
  connect(close, &QToolButton::clicked, this, &EpisodeTimeline::close_requested);
}

EpisodeTimeline::~EpisodeTimeline() = default;

void EpisodeTimeline::open(std::unique_ptr<recording::EpisodeReader> episode) {
  set_playing(false);
  ep_ = std::move(episode);
  traced_ = -1;
  index_ = 0;
  scene_->clear_trace();
  name_->setText(QFileInfo(QString::fromStdString(ep_->path())).fileName() +
                 (ep_->complete() ? QString() : tr(" (incomplete)")));
  const QSignalBlocker block(slider_);
  slider_->setRange(0, static_cast<int>(ep_->size() > 0 ? ep_->size() - 1 : 0));
  slider_->setValue(0);
  show_index(0);
}

void EpisodeTimeline::close_episode() {
  set_playing(false);
  ep_.reset();
  traced_ = -1;
}

void EpisodeTimeline::set_index(size_t index) {
  if (!ep_ || ep_->size() == 0) return;
  index = std::min(index, ep_->size() - 1);
  if (slider_->value() != static_cast<int>(index)) {
    slider_->setValue(static_cast<int>(index));  // -> show_index
  } else {
    show_index(index);
  }
}

void EpisodeTimeline::show_index(size_t index) {
  if (!ep_ || ep_->size() == 0) return;
  index = std::min(index, ep_->size() - 1);
  index_ = index;
  // The chalk trace up to `index`: extend it going forward, rebuild it going back.
  if (static_cast<long long>(index) < traced_) {
    scene_->clear_trace();
    traced_ = -1;
  }
  for (size_t i = static_cast<size_t>(traced_ + 1); i <= index; ++i) {
    scene_->add_record(ep_->record(i));
  }
  traced_ = static_cast<long long>(index);
  const TickRecord r = ep_->record(index);
  scene_->show_state(r);
  scene_->update();
  // The plots: the window ending at this time.
  plots_->clear();
  for (size_t i = ep_->index_at(r.t - kPlotWindowS); i <= index; ++i) plots_->add(ep_->record(i));
  plots_->refresh();
  time_->setText(tr("t = %1 / %2 s  (tick %3)")
                     .arg(r.t, 0, 'f', 3)
                     .arg(ep_->time(ep_->size() - 1), 0, 'f', 3)
                     .arg(r.tick));
}

void EpisodeTimeline::set_playing(bool playing) {
  if (playing && (!ep_ || ep_->size() == 0)) playing = false;
  if (playing && index_ + 1 >= ep_->size()) set_index(0);  // at the end: play from the start
  if (play_->isChecked() != playing) {
    const QSignalBlocker block(play_);
    play_->setChecked(playing);
  }
  play_->setText(playing ? tr("❚❚ Pause") : tr("▶ Play"));
  if (playing) {
    play_t_ = ep_->time(index_);
    play_wall_ms_ = QDateTime::currentMSecsSinceEpoch();
    timer_->start();
  } else {
    timer_->stop();
  }
}

bool EpisodeTimeline::playing() const { return timer_->isActive(); }

void EpisodeTimeline::advance() {
  if (!ep_) return;
  const qint64 now = QDateTime::currentMSecsSinceEpoch();
  const double t = play_t_ + (now - play_wall_ms_) / 1000.0;
  set_index(ep_->index_at(t));
  if (index_ + 1 >= ep_->size()) set_playing(false);
}

}  // namespace teleop::gui
