#include "main_window.h"

#include <QAction>
#include <QApplication>
#include <QDateTime>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStackedWidget>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTableWidget>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <cmath>

#include "episode_timeline.h"
#include "main_window_util.h"
#include "params_dock.h"
#include "plot_dock.h"
#include "recording_control.h"
#include "safety_status.h"
#include "scene_view.h"
#include "teleop/core/types.h"
#include "teleop/engine/session.h"
#include "teleop/host/scenario_paths.h"
#include "teleop/sdk/gui_panel.h"
#include "teleop_panel.h"

namespace teleop::gui {

MainWindow::MainWindow(const QStringList& plugin_dirs, QWidget* parent) : QMainWindow(parent) {
  host_.load_all(host::PluginHost::search_path(plugin_dirs), registry_);
  resource_dir_ = host::resource_dir();
  runner_ = std::make_unique<LoopRunner>();

  // Central area: the safety banner above the 3D view.
  auto* central = new QWidget(this);
  auto* v = new QVBoxLayout(central);
  v->setContentsMargins(0, 0, 0, 0);
  v->setSpacing(0);
  banner_ = new QWidget(central);
  banner_->setObjectName(QStringLiteral("safetyBanner"));
  banner_->setStyleSheet(
      QStringLiteral("#safetyBanner { background: #c0141e; } QLabel { color: white; "
                     "font-size: 16pt; font-weight: bold; }"));
  auto* bl = new QHBoxLayout(banner_);
  banner_text_ = new QLabel(banner_);
  auto* banner_reset = new QPushButton(tr("Reset"), banner_);
  connect(banner_reset, &QPushButton::clicked, this, &MainWindow::reset);
  bl->addWidget(banner_text_, 1);
  bl->addWidget(banner_reset);
  banner_->hide();
  scene_ = new SceneView(central);
  v->addWidget(banner_);
  v->addWidget(scene_, 1);
  recording_ = std::make_unique<RecordingControl>(scene_);
  setCentralWidget(central);

  plots_ = new PlotPanel(this);
  auto* plot_dock = new QDockWidget(tr("Live plots"), this);
  plot_dock->setObjectName(QStringLiteral("plotsDock"));
  plot_dock->setWidget(plots_);
  addDockWidget(Qt::RightDockWidgetArea, plot_dock);

  // The episode timeline: a bottom toolbar across the window, shown while an episode is open.
  timeline_ = new EpisodeTimeline(scene_, plots_, this);
  timeline_bar_ = new QToolBar(tr("Episode timeline"), this);
  timeline_bar_->setObjectName(QStringLiteral("episodeToolbar"));
  timeline_bar_->setMovable(false);
  timeline_bar_->addWidget(timeline_);
  addToolBar(Qt::BottomToolBarArea, timeline_bar_);
  timeline_bar_->hide();
  connect(timeline_, &EpisodeTimeline::close_requested, this, &MainWindow::close_episode);

  params_ = new ParamsPanel(registry_, this);
  // Not "Plugins & parameters": a dock's title is also its tab's text, where "&" is a mnemonic.
  auto* params_dock = new QDockWidget(tr("Parameters"), this);
  params_dock->setToolTip(tr("Plugins and their parameters"));
  params_dock_ = params_dock;
  params_dock->setObjectName(QStringLiteral("paramsDock"));
  params_dock->setWidget(params_);
  addDockWidget(Qt::LeftDockWidgetArea, params_dock);
  connect(params_, &ParamsPanel::apply_requested, this, [this] { apply_parameters(); });

  // Teleop: state panel and run-time modes, tabbed with the parameters (the state shows first).
  teleop_ = new TeleopPanel(this);
  teleop_dock_ = new QDockWidget(tr("Teleop"), this);
  teleop_dock_->setObjectName(QStringLiteral("teleopDock"));
  teleop_dock_->setWidget(teleop_);
  addDockWidget(Qt::LeftDockWidgetArea, teleop_dock_);
  tabifyDockWidget(params_dock, teleop_dock_);
  teleop_dock_->raise();
  connect(teleop_, &TeleopPanel::changed, this, [this](const TeleopModes::Params& p) {
    runner_->set_teleop(p);  // applied between two ticks, logged as a teleop_settings event
    if (lock_t_ && lock_t_->isChecked() != p.lock_translation)
      lock_t_->setChecked(p.lock_translation);
    if (lock_r_ && lock_r_->isChecked() != p.lock_rotation) lock_r_->setChecked(p.lock_rotation);
    statusBar()->showMessage(tr("Teleop modes: scale ×%1%2%3, feedback %4 (at the next tick)")
                                 .arg(p.motion_scale, 0, 'g', 3)
                                 .arg(p.lock_translation ? tr(", translation locked") : QString())
                                 .arg(p.lock_rotation ? tr(", rotation locked") : QString())
                                 .arg(p.feedback_scale, 0, 'g', 3),
                             5000);
  });
  resizeDocks({params_dock, plot_dock}, {380, 420}, Qt::Horizontal);

  // Device dock: the panel a device plugin provides (hidden when it provides none).
  device_stack_ = new QStackedWidget(this);
  device_dock_ = new QDockWidget(tr("Device"), this);
  device_dock_->setObjectName(QStringLiteral("deviceDock"));
  device_dock_->setWidget(device_stack_);
  addDockWidget(Qt::LeftDockWidgetArea, device_dock_);
  splitDockWidget(params_dock, device_dock_, Qt::Vertical);
  device_dock_->hide();

  // Status bar.
  st_time_ = new QLabel(this);
  st_rate_ = new QLabel(this);
  st_overruns_ = new QLabel(this);
  st_contact_ = new QLabel(this);
  st_safety_ = new QLabel(this);
  st_note_ = new QLabel(this);
  st_rec_ = new QLabel(this);
  st_rec_->setObjectName(QStringLiteral("recordIndicator"));
  st_rec_->setStyleSheet(QStringLiteral("color: #d01010; font-weight: bold"));
  st_rec_->hide();
  statusBar()->addPermanentWidget(st_rec_);
  st_peer_ = new QLabel(this);
  st_peer_->setObjectName(QStringLiteral("peerIndicator"));
  st_peer_->hide();
  statusBar()->addPermanentWidget(st_peer_);
  for (QLabel* l : {st_time_, st_rate_, st_overruns_, st_contact_, st_safety_}) {
    l->setMinimumWidth(150);
    statusBar()->addWidget(l);
  }
  statusBar()->addPermanentWidget(st_note_);

  build_menus();
  plots_->setMinimumWidth(380);
  resize(1280, 800);

  drain_timer_ = new QTimer(this);
  connect(drain_timer_, &QTimer::timeout, this, &MainWindow::drain);
  drain_timer_->start(16);  // ~60 Hz
  plot_timer_ = new QTimer(this);
  connect(plot_timer_, &QTimer::timeout, plots_, &PlotPanel::refresh);
  plot_timer_->start(33);  // ~30 Hz
  auto* status_timer = new QTimer(this);
  connect(status_timer, &QTimer::timeout, this, &MainWindow::update_status);
  status_timer->start(200);
  update_status();
}

MainWindow::~MainWindow() {
  stop_recording(QStringLiteral("window closed"));  // finalize the file
  runner_.reset();
}

std::unique_ptr<Session> MainWindow::make_session(const Scenario& sc) {
  auto s = std::make_unique<Session>(sc, registry_, resource_dir_.toStdString());
  // Over a network transport: the remote this session is bound to, and whether the link is
  // authenticated and encrypted (red when it is not). Empty in process.
  const QString peer = QString::fromStdString(s->link().peer());
  st_peer_->setVisible(!peer.isEmpty());
  const bool secure = peer.contains(QStringLiteral("security on"));
  st_peer_->setText(peer.isEmpty() ? QString()
                    : secure       ? tr("Remote %1 (secured)").arg(peer.section(u' ', 1, 1))
                                   : tr("Remote %1 (NOT secured)").arg(peer.section(u' ', 1, 1)));
  st_peer_->setToolTip(peer);
  st_peer_->setStyleSheet(secure ? QString() : QStringLiteral("color: #d01010"));
  return s;
}

QWidget* MainWindow::device_panel() const {
  if (!has_scenario_) return nullptr;
  const auto it = device_panels_.find(scenario_.device.plugin);
  return it == device_panels_.end() ? nullptr : it->second;
}

void MainWindow::update_device_panel(const Scenario& sc) {
  auto it = device_panels_.find(sc.device.plugin);
  if (it == device_panels_.end()) {  // first use of this plugin: ask it for a panel, once
    QWidget* panel = nullptr;
    QString title = tr("Device");
    if (auto* ext = qobject_cast<sdk::GuiPanelPlugin*>(
            host_.instance(BlockKind::kDevice, sc.device.plugin))) {
      panel = ext->create_panel(device_stack_);
      title = ext->panel_title();
      if (panel) {
        panel->setProperty("teleop_panel_title", title);
        device_stack_->addWidget(panel);
      }
    }
    it = device_panels_.emplace(sc.device.plugin, panel).first;
  }
  if (it->second) {
    device_stack_->setCurrentWidget(it->second);
    device_dock_->setWindowTitle(it->second->property("teleop_panel_title").toString());
    if (!device_dock_->isVisible()) {
      device_dock_->show();
      resizeDocks({device_dock_}, {380}, Qt::Vertical);  // room for the pad under the editors
    }
  } else {
    device_dock_->hide();
  }
}

bool MainWindow::open_scenario(const QString& path, const QStringList& sets) {
  Scenario sc;
  std::unique_ptr<Session> session;
  try {
    std::vector<std::string> overrides;
    for (const QString& s : sets) overrides.push_back(s.toStdString());
    sc = load_scenario(path.toStdString(), overrides, registry_);
    session = make_session(sc);
  } catch (const ScenarioError& e) {
    show_error(tr("Scenario not loaded"),
               tr("%1\n\nfile: %2\nline: %3\nkey: %4\n\nThe current scenario stays loaded.")
                   .arg(QString::fromStdString(e.what()), QString::fromStdString(e.file()))
                   .arg(e.line())
                   .arg(QString::fromStdString(e.key())));
    return false;
  } catch (const std::exception& e) {
    show_error(
        tr("Scenario not loaded"),
        tr("%1: %2\n\nThe current scenario stays loaded.").arg(path, QString::fromUtf8(e.what())));
    return false;
  }
  stop_recording(QStringLiteral("scenario switched"));
  if (episode_open()) close_episode();
  show_initial_state(*session);
  runner_->load(std::move(session));
  scenario_ = sc;
  has_scenario_ = true;
  scenario_path_ = path;
  safety_latched_ = false;
  banner_->hide();
  have_last_ = false;
  last_tick_ = -1;
  configure_plots(plots_, sc, registry_);
  scene_->set_scenario(sc, registry_, resource_dir_);
  scene_->show_state(initial_);  // the scenario's initial pose, no force, before Start
  params_->set_scenario(sc);
  teleop_->set_scenario(sc);
  show_teleop_state();
  update_device_panel(sc);
  setWindowTitle(tr("%1 — Teleop Console").arg(QString::fromStdString(sc.name)));
  start_pause_->setText(tr("&Start"));
  add_recent(QFileInfo(path).absoluteFilePath());
  if (!scene_->load_error().isEmpty()) statusBar()->showMessage(scene_->load_error(), 10000);
  return true;
}

bool MainWindow::open_default_scenario(const QStringList& sets) {
  const QStringList files = scenario_files();
  for (const QString& name : host::default_scenario_preference()) {
    for (const QString& f : files) {
      if (QFileInfo(f).completeBaseName() == name) return open_scenario(f, sets);
    }
  }
  return !files.isEmpty() && open_scenario(files.first(), sets);
}

QString MainWindow::scenario_name() const {
  return has_scenario_ ? QString::fromStdString(scenario_.name) : QString();
}

bool MainWindow::safety_banner_visible() const { return banner_->isVisible(); }

void MainWindow::start() {
  if (episode_open()) close_episode();
  if (!has_scenario_ || safety_latched_) return;
  runner_->set_running(true);
  start_pause_->setText(tr("&Pause"));
}

void MainWindow::pause() {
  runner_->set_running(false);
  start_pause_->setText(tr("&Start"));
}

void MainWindow::toggle_run() {
  if (start_pause_->text() == tr("&Pause")) {
    pause();
  } else {
    start();
  }
}

void MainWindow::step_once() {
  if (start_pause_->text() == tr("&Pause")) pause();
  if (!safety_latched_) runner_->step();
}

void MainWindow::reset() {
  if (!has_scenario_) return;
  pause();
  stop_recording(QStringLiteral("reset"));
  try {
    Scenario sc = scenario_;
    sc.teleop = teleop_values(teleop_->params());  // the modes set at run time stay
    auto session = make_session(sc);
    show_initial_state(*session);
    runner_->load(std::move(session));
  } catch (const std::exception& e) {
    show_error(tr("Reset failed"), QString::fromUtf8(e.what()));
    return;
  }
  safety_latched_ = false;
  banner_->hide();
  have_last_ = false;
  last_tick_ = -1;
  plots_->clear();
  scene_->clear_trace();
  scene_->show_state(initial_);
  show_teleop_state();
}

void MainWindow::show_initial_state(const Session& s) { s.initial_record(initial_); }

void MainWindow::show_teleop_state() {
  const Outcome o = runner_->outcome();
  const bool stopped = safety_latched_ || o == Outcome::kSafetyStop || o == Outcome::kChalkBroken;
  const TeleopStatus st = teleop_status(last_, have_last_, stopped);
  teleop_->show_status(st, last_, have_last_);
  scene_->set_teleop_status(st.text, st.colour);
}

bool MainWindow::apply_parameters() {
  if (!has_scenario_) return false;
  Scenario sc;
  QString error;
  if (!params_->edited(sc, error)) {
    last_error_ = error;
    params_->show_status(tr("Refused: %1").arg(error), true);
    return false;
  }
  sc.teleop = teleop_values(teleop_->params());  // keep the run-time teleop modes
  auto refuse = [this](const std::exception& e) {
    last_error_ = QString::fromUtf8(e.what());
    params_->show_status(tr("Refused: %1").arg(last_error_), true);
    return false;
  };
  // Live keys only (gains, thresholds): new blocks swapped in at a tick boundary, no replay.
  std::unique_ptr<Retune> retune;
  try {
    retune = std::make_unique<Retune>(
        prepare_retune(scenario_, sc, registry_, resource_dir_.toStdString()));
  } catch (const std::exception& e) {
    return refuse(e);
  }
  last_error_.clear();
  if (retune->changed.empty()) {
    params_->show_status(tr("Nothing changed."), false);
    return true;
  }
  if (retune->live) {
    retune_keys_ = QString::fromStdString(retune->summary);
    runner_->retune(std::move(retune));
    scenario_ = sc;
    params_->show_status(tr("Applying live at the next tick boundary: %1").arg(retune_keys_),
                         false);
    return true;
  }
  std::unique_ptr<Session> session;
  try {
    session = make_session(sc);
  } catch (const std::exception& e) {
    return refuse(e);
  }
  const bool remote_changed = sc.remote.plugin != scenario_.remote.plugin;
  // The episode's scenario_yaml would no longer describe the run: finalize it.
  stop_recording(QStringLiteral("parameters changed"));
  runner_->reconfigure(std::move(session));
  scenario_ = sc;
  if (remote_changed) scene_->set_scenario(sc, registry_, resource_dir_);
  update_device_panel(sc);
  params_->show_status(tr("Rebuilt at the tick boundary after t = %1 s, replayed from t = 0: %2.")
                           .arg(runner_->sim_time(), 0, 'f', 3)
                           .arg(QString::fromStdString(retune->reason)),
                       false);
  return true;
}

void MainWindow::drain() {
  TickRecord r;
  bool any = false;
  if (episode_open()) {  // the timeline owns the scene and plots; the loop is paused
    while (runner_->ring().pop(r)) {
    }
    LoopSample drop;
    while (runner_->periods().pop(drop)) {
    }
    return;
  }
  LoopSample ls;
  while (runner_->periods().pop(ls)) plots_->add_period(ls);
  while (runner_->ring().pop(r)) {
    if (r.tick <= last_tick_) {  // a new session started: clear the plots and the trace
      plots_->clear();
      scene_->clear_trace();
    }
    last_tick_ = r.tick;
    plots_->add(r);
    scene_->add_record(r);
    recording_->add(r);  // after the trace: a camera frame shows the trace up to r
    if (r.events & kEventSafetyStop) safety_latched_ = true;
    if (const QString m = safety_event_text(r.events, r.t); !m.isEmpty())  // safety events
      statusBar()->showMessage(m, 8000);
    if (r.events & kEventParamsRetuned) {
      const QString m = tr("Applied live at t = %1 s: %2").arg(r.t, 0, 'f', 3).arg(retune_keys_);
      params_->show_status(m, false);
      statusBar()->showMessage(m, 8000);
    }
    last_ = r;
    any = true;
  }
  recording_->end_drain();
  if (any) {
    have_last_ = true;
    scene_->show_state(last_);
  }
  const Outcome o = runner_->outcome();
  // The run ended (duration, safety stop, chalk broken) and every record is drained: finalize.
  if (recording_->active() && o != Outcome::kRunning && !any && !runner_->running()) {
    stop_recording(QString::fromLatin1(to_string(o)));
  }
  if ((o == Outcome::kSafetyStop || o == Outcome::kChalkBroken || safety_latched_) &&
      !banner_->isVisible() && has_scenario_) {
    safety_latched_ = true;
    banner_text_->setText(
        tr("%1 at t = %2 s — the run is stopped. Press Reset to continue.")
            .arg(o == Outcome::kChalkBroken ? tr("CHALK BROKEN") : tr("SAFETY STOP"))
            .arg(last_.t, 0, 'f', 3));
    banner_->show();
    pause();
  }
  if (start_pause_->text() == tr("&Pause") && !runner_->running() && o != Outcome::kRunning)
    pause();
  show_teleop_state();
  scene_->update();
}

void MainWindow::update_status() {
  const double total = has_scenario_ ? scenario_.duration : 0.0;
  st_time_->setText(tr("t = %1 / %2 s").arg(runner_->sim_time(), 0, 'f', 2).arg(total, 0, 'f', 0));
  st_rate_->setText(runner_->running() ? tr("loop %1 Hz").arg(runner_->loop_rate_hz(), 0, 'f', 0)
                                       : tr("loop paused"));
  st_overruns_->setText(tr("overruns %1 (max late %2 ms)")
                            .arg(runner_->overruns())
                            .arg(runner_->max_lateness_us() / 1000.0, 0, 'f', 2));
  st_contact_->setText(have_last_ ? tr("contact: %1").arg(contact_name(last_.contact_state))
                                  : tr("contact: —"));
  const Outcome o = runner_->outcome();
  st_safety_->setText(tr("safety: %1").arg(QLatin1String(to_string(o))));
  st_safety_->setStyleSheet(
      o == Outcome::kRunning || o == Outcome::kSuccess
          ? QString()
          : QStringLiteral("color: white; background: #c0141e; font-weight: bold"));
  update_record_indicator();
  st_note_->setText(tr("%1 · 3D %2 fps")
                        .arg(QString::fromStdString(runner_->scheduling_note()))
                        .arg(scene_->fps(), 0, 'f', 0));
}

}  // namespace teleop::gui
