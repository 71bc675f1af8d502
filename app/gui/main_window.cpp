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
#include "params_dock.h"
#include "plot_dock.h"
#include "recording_control.h"
#include "safety_status.h"
#include "scene_view.h"
#include "teleop/core/types.h"
#include "teleop/engine/session.h"
#include "teleop/host/scenario_paths.h"
#include "teleop/sdk/gui_panel.h"

namespace teleop::gui {

namespace {

const char* contact_name(std::uint8_t s) {
  switch (static_cast<ContactState>(s)) {
    case ContactState::kNoContact:
      return "no contact";
    case ContactState::kCollision:
      return "collision";
    case ContactState::kPenetration:
      return "penetration";
    case ContactState::kSaturation:
      return "saturation";
  }
  return "?";
}

int axis_index(const Scenario& sc) {
  if (sc.metrics.contains("axis")) {
    const std::string& a = sc.metrics.get("axis").text;
    if (a == "x") return 0;
    if (a == "y") return 1;
  }
  return 2;
}

double metric_value(const Scenario& sc, const char* key, double fallback) {
  return sc.metrics.contains(key) && !sc.metrics.get(key).numbers.empty()
             ? sc.metrics.get(key).numbers[0]
             : fallback;
}

V3 vec_or(const ParamValues& p, const char* a, const char* b, V3 fallback) {
  for (const char* key : {a, b}) {
    if (p.contains(key) && p.get(key).numbers.size() == 3) {
      const auto& n = p.get(key).numbers;
      return {n[0], n[1], n[2]};
    }
  }
  return fallback;
}

// Configures the plots from the scenario: board normal/point in R_b, the normal in the device
// frame (R_Hb->Rb transposed), the metrics axis and the freehand figures.
void configure_plots(PlotPanel* plots, const Scenario& sc) {
  V3 n = vec_or(sc.remote.values, "board.normal", "wall.normal", {0, 0, 1});
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (len > 0) n = {n[0] / len, n[1] / len, n[2] / len};
  const V3 point = vec_or(sc.remote.values, "board.point", "wall.point", {0, 0, 0});
  V3 nd = n;
  if (sc.mapping.contains("rotation") && sc.mapping.get("rotation").numbers.size() == 9) {
    const auto& r = sc.mapping.get("rotation").numbers;  // rows of R_Hb->Rb
    for (int c = 0; c < 3; ++c) nd[c] = r[c] * n[0] + r[3 + c] * n[1] + r[6 + c] * n[2];
  }
  plots->configure(axis_index(sc), n, point, nd, metric_value(sc, "human_mean_N", -7.25),
                   metric_value(sc, "human_peak_N", -12.16));
  const bool passivity = sc.passivity.contains("mode") && sc.passivity.text("mode") != "off";
  plots->set_passivity(passivity, passivity ? sc.passivity.scalar("power_scale") : 1.0);
}

}  // namespace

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
  auto* params_dock = new QDockWidget(tr("Plugins & parameters"), this);
  params_dock->setObjectName(QStringLiteral("paramsDock"));
  params_dock->setWidget(params_);
  addDockWidget(Qt::LeftDockWidgetArea, params_dock);
  connect(params_, &ParamsPanel::apply_requested, this, [this] { apply_parameters(); });
  resizeDocks({params_dock, plot_dock}, {270, 470}, Qt::Horizontal);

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

void MainWindow::build_menus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(
      tr("Open &episode…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O), this, [this] {
        const QString f = QFileDialog::getOpenFileName(this, tr("Open episode"),
                                                       QFileInfo(default_episode_path()).path(),
                                                       tr("HDF5 episodes (*.h5 *.hdf5)"));
        if (!f.isEmpty()) open_episode(f);
      });
  file->addAction(tr("&Close episode"), this, &MainWindow::close_episode);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  scenario_menu_ = menuBar()->addMenu(tr("&Scenario"));
  recent_menu_ = new QMenu(tr("&Recent"), this);
  rebuild_scenario_menu();

  QMenu* sim = menuBar()->addMenu(tr("S&imulation"));
  start_pause_ = sim->addAction(tr("&Start"), this, &MainWindow::toggle_run);
  start_pause_->setShortcut(Qt::Key_Space);
  start_pause_->setShortcutContext(Qt::WindowShortcut);
  step_ = sim->addAction(tr("Single s&tep"), this, &MainWindow::step_once);
  step_->setShortcut(Qt::Key_Period);
  reset_ = sim->addAction(tr("&Reset"), this, &MainWindow::reset);
  reset_->setShortcut(Qt::CTRL | Qt::Key_R);

  QMenu* rec = menuBar()->addMenu(tr("&Record"));
  record_ = rec->addAction(tr("● &Record"), this, &MainWindow::toggle_recording);
  record_->setCheckable(true);
  record_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R));
  record_->setToolTip(tr("Start/stop recording an HDF5 episode (default file name)"));
  rec->addAction(tr("Record &to…"), this, [this] {
    const QString f = QFileDialog::getSaveFileName(
        this, tr("Record episode to"), default_episode_path(), tr("HDF5 episodes (*.h5 *.hdf5)"));
    if (!f.isEmpty()) start_recording(f);
  });
  record_images_ = rec->addAction(tr("Record camera &images (3D view)"));
  record_images_->setCheckable(true);
  record_images_->setChecked(true);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(tr("Camera: &front"), QKeySequence(Qt::ALT | Qt::Key_1), this,
                  [this] { scene_->set_camera(CameraPreset::kFront); });
  view->addAction(tr("Camera: &side"), QKeySequence(Qt::ALT | Qt::Key_2), this,
                  [this] { scene_->set_camera(CameraPreset::kSide); });
  view->addAction(tr("Camera: &tool"), QKeySequence(Qt::ALT | Qt::Key_3), this,
                  [this] { scene_->set_camera(CameraPreset::kTool); });
  view->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());

  QMenu* plugins = menuBar()->addMenu(tr("&Plugins"));
  plugins->addAction(tr("&Plugins…"), this, &MainWindow::show_plugins_dialog);

  QToolBar* tb = addToolBar(tr("Simulation"));
  tb->setObjectName(QStringLiteral("simToolbar"));
  tb->addAction(start_pause_);
  tb->addAction(step_);
  tb->addAction(reset_);
  tb->addAction(record_);
  tb->addSeparator();
  tb->addAction(tr("Front"), this, [this] { scene_->set_camera(CameraPreset::kFront); });
  tb->addAction(tr("Side"), this, [this] { scene_->set_camera(CameraPreset::kSide); });
  tb->addAction(tr("Tool"), this, [this] { scene_->set_camera(CameraPreset::kTool); });
}

QString MainWindow::user_scenario_dir() {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation))
      .filePath(QStringLiteral("teleop-console/scenarios"));
}

QStringList MainWindow::scenario_files() const {
  QStringList files;
  for (const QString& dir :
       {QDir(resource_dir_).filePath(QStringLiteral("scenarios")), user_scenario_dir()}) {
    const QDir d(dir);
    for (const QString& f : d.entryList({QStringLiteral("*.yaml"), QStringLiteral("*.yml")},
                                        QDir::Files, QDir::Name)) {
      files << d.absoluteFilePath(f);
    }
  }
  return files;
}

void MainWindow::rebuild_scenario_menu() {
  scenario_menu_->clear();
  scenario_actions_.clear();
  const QStringList files = scenario_files();
  for (int i = 0; i < files.size(); ++i) {
    const QString path = files[i];
    QAction* a = scenario_menu_->addAction(QFileInfo(path).completeBaseName(), this,
                                           [this, path] { open_scenario(path); });
    a->setToolTip(path);
    if (i < 9) a->setShortcut(QKeySequence(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_1 + i)));
    scenario_actions_ << a;
  }
  scenario_menu_->addSeparator();
  scenario_menu_->addAction(tr("&Open scenario…"), QKeySequence::Open, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Open scenario"), user_scenario_dir(),
                                                   tr("Scenarios (*.yaml *.yml)"));
    if (!f.isEmpty()) open_scenario(f);
  });
  recent_menu_->clear();
  const QStringList recent = QSettings().value(QStringLiteral("recentScenarios")).toStringList();
  for (const QString& r : recent) recent_menu_->addAction(r, this, [this, r] { open_scenario(r); });
  recent_menu_->setEnabled(!recent.isEmpty());
  scenario_menu_->addMenu(recent_menu_);
  scenario_menu_->addSeparator();
  scenario_menu_->addAction(tr("Re&fresh list"), this, &MainWindow::rebuild_scenario_menu);
}

void MainWindow::add_recent(const QString& path) {
  QSettings s;
  QStringList recent = s.value(QStringLiteral("recentScenarios")).toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > 8) recent.removeLast();
  s.setValue(QStringLiteral("recentScenarios"), recent);
  rebuild_scenario_menu();
}

void MainWindow::show_error(const QString& title, const QString& text) {
  last_error_ = text;
  auto* box = new QMessageBox(QMessageBox::Critical, title, text, QMessageBox::Ok, this);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();  // non-blocking: the loop and the GUI keep running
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
  runner_->load(std::move(session));
  scenario_ = sc;
  has_scenario_ = true;
  scenario_path_ = path;
  safety_latched_ = false;
  banner_->hide();
  have_last_ = false;
  last_tick_ = -1;
  configure_plots(plots_, sc);
  scene_->set_scenario(sc, resource_dir_);
  params_->set_scenario(sc);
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
    runner_->load(make_session(scenario_));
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
  std::unique_ptr<Session> session;
  try {
    session = make_session(sc);
  } catch (const std::exception& e) {
    last_error_ = QString::fromUtf8(e.what());
    params_->show_status(tr("Refused: %1").arg(last_error_), true);
    return false;
  }
  const bool remote_changed = sc.remote.plugin != scenario_.remote.plugin;
  // The episode's scenario_yaml would no longer describe the run: finalize it.
  stop_recording(QStringLiteral("parameters changed"));
  runner_->reconfigure(std::move(session));
  scenario_ = sc;
  if (remote_changed) scene_->set_scenario(sc, resource_dir_);
  update_device_panel(sc);
  last_error_.clear();
  params_->show_status(
      tr("Applied at the tick boundary after t = %1 s.").arg(runner_->sim_time(), 0, 'f', 3),
      false);
  return true;
}

void MainWindow::drain() {
  TickRecord r;
  bool any = false;
  if (episode_open()) {  // the timeline owns the scene and plots; the loop is paused
    while (runner_->ring().pop(r)) {
    }
    return;
  }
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
  st_contact_->setText(have_last_
                           ? tr("contact: %1").arg(QLatin1String(contact_name(last_.contact_state)))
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
  scene_->set_scenario(sc, resource_dir_);
  configure_plots(plots_, sc);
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
    scene_->set_scenario(scenario_, resource_dir_);
    configure_plots(plots_, scenario_);
    if (have_last_) scene_->show_state(last_);
    setWindowTitle(tr("%1 — Teleop Console").arg(QString::fromStdString(scenario_.name)));
  }
}

void MainWindow::show_plugins_dialog() {
  QDialog dlg(this);
  dlg.setWindowTitle(tr("Plugins"));
  auto* table = new QTableWidget(static_cast<int>(host_.records().size()), 6, &dlg);
  table->setHorizontalHeaderLabels(
      {tr("id"), tr("version"), tr("kind"), tr("status"), tr("path"), tr("error")});
  int row = 0;
  for (const host::PluginRecord& r : host_.records()) {
    const QStringList cells{
        r.id,   r.version,
        r.kind, r.loaded ? tr("loaded") : (r.built ? tr("FAILED") : tr("missing")),
        r.path, r.error};
    for (int c = 0; c < cells.size(); ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (!r.loaded) item->setForeground(QColor(190, 0, 0));
      table->setItem(row, c, item);
    }
    ++row;
  }
  table->horizontalHeader()->setStretchLastSection(true);
  table->resizeColumnsToContents();
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, &dlg);
  connect(buttons, &QDialogButtonBox::rejected, &dlg, &QDialog::reject);
  auto* layout = new QVBoxLayout(&dlg);
  layout->addWidget(new QLabel(
      tr("Search path: %1").arg(host::PluginHost::search_path({}).join(QStringLiteral(", ")))));
  layout->addWidget(table);
  layout->addWidget(buttons);
  dlg.resize(900, 400);
  dlg.exec();
}

}  // namespace teleop::gui
