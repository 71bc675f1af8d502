// The main window's recording (Record menu) and episode timeline (File > Open episode).
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QLabel>
#include <QStandardPaths>
#include <QStatusBar>
#include <QToolBar>
#include <cmath>

#include "episode_timeline.h"
#include "main_window.h"
#include "main_window_util.h"
#include "plot_dock.h"
#include "recording_control.h"
#include "scene_view.h"

namespace teleop::gui {

QString MainWindow::default_episode_path() const {
  const QString dir = QDir(QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation))
                          .filePath(QStringLiteral("teleop-console/episodes"));
  QString name = has_scenario_ ? QFileInfo(scenario_path_).completeBaseName() : QString();
  if (name.isEmpty()) name = QStringLiteral("episode");
  return QDir(dir).filePath(
      QStringLiteral("%1-%2.h5")
          .arg(name, QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"))));
}

bool MainWindow::recording() const { return recording_->active(); }

bool MainWindow::start_recording(const QString& path_in) {
  if (!has_scenario_ || episode_open()) {
    show_error(tr("Not recording"), tr("Load a scenario (and close the episode) first."));
    update_record_indicator();
    return false;
  }
  const QString path = path_in.isEmpty() ? default_episode_path() : path_in;
  QDir().mkpath(QFileInfo(path).absolutePath());
  try {
    recording_->start(path, gui_episode_info(scenario_, registry_), record_images_->isChecked());
  } catch (const std::exception& e) {
    show_error(tr("Not recording"), QString::fromUtf8(e.what()));
    update_record_indicator();
    return false;
  }
  last_error_.clear();
  update_record_indicator();
  return true;
}

bool MainWindow::stop_recording(const QString& outcome) {
  if (!recording_ || !recording_->active()) return true;
  bool ok = true;
  try {
    last_summary_ = recording_->stop(outcome.toStdString());
    statusBar()->showMessage(tr("Recorded %1").arg(last_summary_), 10000);
  } catch (const std::exception& e) {
    ok = false;
    show_error(tr("Recording failed"), QString::fromUtf8(e.what()));
  }
  update_record_indicator();
  return ok;
}

void MainWindow::toggle_recording() {
  if (recording_->active()) {
    stop_recording();
  } else {
    start_recording();
  }
}

void MainWindow::update_record_indicator() {
  const bool on = recording_->active();
  if (record_->isChecked() != on) record_->setChecked(on);
  record_->setText(on ? tr("■ Stop &recording") : tr("● &Record"));
  st_rec_->setVisible(on);
  if (!on) return;
  const double s = recording_->elapsed_s();
  QString text = tr("● REC %1:%2  %3  %4 ticks")
                     .arg(static_cast<int>(s) / 60, 2, 10, QLatin1Char('0'))
                     .arg(std::fmod(s, 60.0), 4, 'f', 1, QLatin1Char('0'))
                     .arg(QFileInfo(recording_->path()).fileName())
                     .arg(recording_->ticks());
  if (recording_->frames() > 0) {
    text += tr(", %1 frames (%2 repeated)")
                .arg(recording_->frames())
                .arg(recording_->repeated_frames());
  }
  st_rec_->setText(text);
}

bool MainWindow::episode_open() const { return timeline_->episode() != nullptr; }

bool MainWindow::open_episode(const QString& path) {
  std::unique_ptr<recording::EpisodeReader> ep;
  try {
    ep = std::make_unique<recording::EpisodeReader>(path.toStdString());
  } catch (const std::exception& e) {
    show_error(tr("Episode not opened"), QString::fromUtf8(e.what()));
    return false;
  }
  // The scene (board, arm) comes from the episode's resolved scenario; when it no longer loads
  // (a plugin missing here), the current scenario's scene is used and the status bar says why.
  Scenario sc = scenario_;
  QString scene_note;
  try {
    // Relative paths in the resolved YAML are the defaults (e.g. urdf: robots/ur5e.urdf), which
    // are relative to the resource folder.
    sc = load_scenario_text(ep->scenario_yaml(), path.toStdString() + " (scenario_yaml)",
                            resource_dir_.toStdString(), {}, registry_);
  } catch (const std::exception& e) {
    if (!has_scenario_) {
      show_error(tr("Episode not opened"), QString::fromUtf8(e.what()));
      return false;
    }
    scene_note = tr("episode scenario not loaded (%1): showing it in the current scene")
                     .arg(QString::fromUtf8(e.what()));
  }
  pause();
  stop_recording(QStringLiteral("episode opened"));
  scene_->set_scenario(sc, registry_, resource_dir_);
  configure_plots(plots_, sc, registry_);
  timeline_->open(std::move(ep));
  timeline_bar_->show();
  setWindowTitle(tr("%1 — episode %2 — Teleop Console")
                     .arg(QString::fromStdString(sc.name), QFileInfo(path).fileName()));
  if (!scene_note.isEmpty()) statusBar()->showMessage(scene_note, 15000);
  last_error_.clear();
  return true;
}

void MainWindow::close_episode() {
  if (!episode_open()) return;
  timeline_->close_episode();
  timeline_bar_->hide();
  plots_->clear();
  if (has_scenario_) {
    scene_->set_scenario(scenario_, registry_, resource_dir_);
    configure_plots(plots_, scenario_, registry_);
    if (have_last_) scene_->show_state(last_);
    setWindowTitle(tr("%1 — Teleop Console").arg(QString::fromStdString(scenario_.name)));
  }
}

}  // namespace teleop::gui
