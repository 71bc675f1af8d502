#pragma once
/// \file The episode timeline (File > Open Episode, docs/gui.md): a slider over the ticks of a
/// recorded HDF5 episode, play/pause and the time, read through recording::EpisodeReader. Moving
/// it drives the 3D view (robot joints, end effector, markers, the chalk trace up to that time)
/// and the plots (the 10 s window ending at that time) from the recorded `/raw/` streams, while
/// the live loop is stopped.
#include <QWidget>
#include <memory>

#include "teleop/recording/episode_reader.h"

class QLabel;
class QSlider;
class QTimer;
class QToolButton;

namespace teleop::gui {

class PlotPanel;
class SceneView;

/// The timeline bar (shown under the 3D view while an episode is open).
class EpisodeTimeline : public QWidget {
  Q_OBJECT
 public:
  EpisodeTimeline(SceneView* scene, PlotPanel* plots, QWidget* parent = nullptr);
  ~EpisodeTimeline() override;

  /// Takes the opened episode and shows its first tick.
  void open(std::unique_ptr<recording::EpisodeReader> episode);
  /// Stops playing and forgets the episode.
  void close_episode();
  /// The open episode (nullptr when none).
  const recording::EpisodeReader* episode() const { return ep_.get(); }
  /// Shows raw row `index` (clamped): scene, trace and plots follow.
  void set_index(size_t index);
  /// The row shown.
  size_t index() const { return index_; }
  /// Plays from the current row at real time (true) or pauses (false).
  void set_playing(bool playing);
  bool playing() const;
  QSlider* slider() const { return slider_; }

 signals:
  /// Emitted by the close button.
  void close_requested();

 private:
  void show_index(size_t index);
  void advance();

  SceneView* scene_;
  PlotPanel* plots_;
  std::unique_ptr<recording::EpisodeReader> ep_;
  QSlider* slider_;
  QToolButton* play_;
  QLabel* time_;
  QLabel* name_;
  QTimer* timer_;
  size_t index_ = 0;
  long long traced_ = -1;  // last row added to the scene's trace
  double play_t_ = 0.0;
  qint64 play_wall_ms_ = 0;
};

}  // namespace teleop::gui
