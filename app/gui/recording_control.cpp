#include "recording_control.h"

#include <QFileInfo>

#include "scene_view.h"
#include "teleop/recording/episode_info.h"

#ifndef TELEOP_VERSION
#define TELEOP_VERSION "unknown"
#endif

namespace teleop::gui {

recording::EpisodeInfo gui_episode_info(const Scenario& sc, const BlockRegistry& registry,
                                        double record_rate_hz) {
  recording::EpisodeInfo info =
      recording::episode_info(sc, registry, record_rate_hz, TELEOP_VERSION);
  info.attributes.emplace_back("recorded_from", "gui");
  return info;
}

RecordingControl::~RecordingControl() {
  try {
    stop("window closed");
  } catch (...) {  // nothing to report to in a destructor; the file keeps the last flush
  }
}

void RecordingControl::start(const QString& path, recording::EpisodeInfo info, bool images) {
  if (active()) stop("stopped");
  decimation_ = recording::decimation(info.rate_hz, info.record_rate_hz);
  images_ = images && scene_ != nullptr;
  info.cameras.clear();
  if (images_) {
    info.cameras.push_back({"view", kCameraWidth, kCameraHeight,
                            "the GUI's 3D view (the operator's camera), rendered at each ACT row"});
  }
  rec_ = std::make_unique<recording::AsyncEpisodeRecorder>(path.toStdString(), info);
  path_ = QFileInfo(path).absoluteFilePath();
  captures_ = 0;
  gui_repeats_ = 0;
  captured_ = 0;
  capture_ms_ = 0.0;
  last_tick_ = -1;
  wall_.start();
}

void RecordingControl::add(const TickRecord& r) {
  if (!rec_) return;
  if (r.tick <= last_tick_) return;  // a new session: the caller stops before loading one
  last_tick_ = r.tick;
  rec_->push(r);
  if (!images_ || r.tick % decimation_ != 0) return;
  if (captures_ > 0 && drain_ms_ >= kCaptureBudgetMsPerDrain) {
    ++gui_repeats_;
    rec_->push_frame(0, {}, r.tick);  // the GUI is behind: repeat the previous frame
    return;
  }
  ++captures_;
  QElapsedTimer t;
  t.start();
  scene_->show_state(r);
  std::vector<std::uint8_t> rgb = scene_->capture_rgb(kCameraWidth, kCameraHeight);
  const double ms = t.nsecsElapsed() * 1e-6;
  capture_ms_ += ms;
  drain_ms_ += ms;
  ++captured_;
  rec_->push_frame(0, std::move(rgb), r.tick);
}

long long RecordingControl::repeated_frames() const {
  return rec_ && images_ ? rec_->repeated_frames(0) : 0;
}

QString RecordingControl::stop(const std::string& outcome) {
  if (!rec_) return QString();
  std::unique_ptr<recording::AsyncEpisodeRecorder> rec = std::move(rec_);
  rec->finish(outcome);  // throws on a write error (rec_ is already cleared)
  QString s = QStringLiteral("episode %1 (%2 ticks, %3 rows")
                  .arg(path_)
                  .arg(rec->ticks())
                  .arg(rec->act_rows());
  if (images_) {
    s +=
        QStringLiteral(", %1 frames, %2 repeated").arg(rec->frames(0)).arg(rec->repeated_frames(0));
  }
  return s + QLatin1Char(')');
}

}  // namespace teleop::gui
