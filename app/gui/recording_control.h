#pragma once
/// \file Recording from the GUI (docs/recording.md): the records the GUI drains from the loop's
/// SPSC ring (copies; the GUI never touches live loop state) are queued, in order, to the same
/// EpisodeRecorder as headless `--record`, running on its own writer thread
/// (recording::AsyncEpisodeRecorder). At each ACT row the 3D view is rendered and captured as the
/// `view` camera frame, on the GUI thread, and queued behind that row's record.
#include <QElapsedTimer>
#include <QString>
#include <memory>

#include "teleop/engine/registry.h"
#include "teleop/engine/scenario.h"
#include "teleop/engine/tick_record.h"
#include "teleop/recording/async_recorder.h"

namespace teleop::gui {

class SceneView;

/// Size of the `view` camera frames (pixels).
inline constexpr int kCameraWidth = 320;
inline constexpr int kCameraHeight = 240;
/// Frames are rendered during one GUI drain until this much GUI-thread time is spent on them
/// (at least one per drain); further ACT rows of the same drain (the GUI fell behind the loop)
/// repeat the last frame (`repeated_frames` attribute).
inline constexpr double kCaptureBudgetMsPerDrain = 30.0;

/// The root attributes of an episode recorded from the GUI, as headless `--record` writes them
/// (scenario YAML, seed, rates, plugin ids/versions, `sim`) plus `recorded_from` = "gui".
recording::EpisodeInfo gui_episode_info(const Scenario& sc, const BlockRegistry& registry,
                                        double record_rate_hz = recording::kDefaultRecordRateHz);

/// One GUI recording at a time.
class RecordingControl {
 public:
  /// `scene` renders the camera frames (nullptr or cameras off: no images).
  explicit RecordingControl(SceneView* scene) : scene_(scene) {}
  ~RecordingControl();

  /// Starts recording to `path` (truncates it). `info.cameras` is filled here when `images` is
  /// true. Throws std::runtime_error / std::invalid_argument with a user message.
  void start(const QString& path, recording::EpisodeInfo info, bool images);
  /// Finalizes the file; returns a one-line summary. Throws std::runtime_error on a write error.
  /// No-op ("") when not recording.
  QString stop(const std::string& outcome);
  bool active() const { return rec_ != nullptr; }

  /// One drained record, in order (GUI thread); at an ACT row, renders and queues the frame.
  /// The scene must already hold the trace up to `r` (SceneView::add_record).
  void add(const TickRecord& r);
  /// Call at the end of each drain: resets the per-drain capture budget and returns the frames
  /// rendered during this drain (the view then already shows a fresh render).
  int end_drain() {
    const int n = captures_;
    captures_ = 0;
    drain_ms_ = 0.0;
    return n;
  }

  QString path() const { return path_; }
  double elapsed_s() const { return active() ? wall_.elapsed() / 1000.0 : 0.0; }
  long long ticks() const { return rec_ ? rec_->ticks() : 0; }
  long long frames() const { return rec_ && images_ ? rec_->frames(0) : 0; }
  long long repeated_frames() const;
  /// Mean wall time of one frame capture on the GUI thread (ms), over this recording.
  double mean_capture_ms() const { return captured_ ? capture_ms_ / captured_ : 0.0; }

 private:
  SceneView* scene_;
  std::unique_ptr<recording::AsyncEpisodeRecorder> rec_;
  QString path_;
  QElapsedTimer wall_;
  bool images_ = false;
  int decimation_ = 20;
  int captures_ = 0;
  double drain_ms_ = 0.0;  // capture time spent in this drain
  long long gui_repeats_ = 0;
  long long captured_ = 0;
  double capture_ms_ = 0.0;
  std::int64_t last_tick_ = -1;
};

}  // namespace teleop::gui
