#include "main_window.h"

#include "teleop/host/scenario_paths.h"

#include <QAction>
#include <QApplication>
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

#include "params_dock.h"
#include "plot_dock.h"
#include "safety_status.h"
#include "scene_view.h"
#include "teleop/core/types.h"
#include "teleop/engine/session.h"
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
  setCentralWidget(central);

  plots_ = new PlotPanel(this);
  auto* plot_dock = new QDockWidget(tr("Live plots"), this);
  plot_dock->setObjectName(QStringLiteral("plotsDock"));
  plot_dock->setWidget(plots_);
  addDockWidget(Qt::RightDockWidgetArea, plot_dock);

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

MainWindow::~MainWindow() { runner_.reset(); }

void MainWindow::build_menus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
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
  return std::make_unique<Session>(sc, registry_, resource_dir_.toStdString());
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
  while (runner_->ring().pop(r)) {
    if (r.tick <= last_tick_) {  // a new session started: clear the plots and the trace
      plots_->clear();
      scene_->clear_trace();
    }
    last_tick_ = r.tick;
    plots_->add(r);
    scene_->add_record(r);
    if (r.events & kEventSafetyStop) safety_latched_ = true;
    if (const QString m = safety_event_text(r.events, r.t); !m.isEmpty())  // safety events
      statusBar()->showMessage(m, 8000);
    last_ = r;
    any = true;
  }
  if (any) {
    have_last_ = true;
    scene_->show_state(last_);
  }
  const Outcome o = runner_->outcome();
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
  st_note_->setText(tr("%1 · 3D %2 fps")
                        .arg(QString::fromStdString(runner_->scheduling_note()))
                        .arg(scene_->fps(), 0, 'f', 0));
}

void MainWindow::show_plugins_dialog() {
  QDialog dlg(this);
  dlg.setWindowTitle(tr("Plugins"));
  auto* table = new QTableWidget(static_cast<int>(host_.records().size()), 6, &dlg);
  table->setHorizontalHeaderLabels(
      {tr("id"), tr("version"), tr("kind"), tr("status"), tr("path"), tr("error")});
  int row = 0;
  for (const host::PluginRecord& r : host_.records()) {
    const QStringList cells{r.id,   r.version, r.kind, r.loaded ? tr("loaded") : tr("FAILED"),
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
