// The main window's menus, toolbar and dialogs (plugins, shortcuts) and the user's scenarios.
#include <QAction>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QInputDialog>
#include <QKeySequence>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTableWidget>
#include <QToolBar>
#include <QVBoxLayout>
#include <algorithm>

#include "main_window.h"
#include "main_window_util.h"
#include "params_dock.h"
#include "plot_dock.h"
#include "scene_view.h"
#include "teleop_panel.h"

namespace teleop::gui {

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
  file->addAction(tr("&Save parameters as my scenario…"), QKeySequence::Save, this, [this] {
    bool ok = false;
    const QString name = QInputDialog::getText(
        this, tr("Save as my scenario"),
        tr("Name (saved in %1; it then appears in the Scenario menu):").arg(user_scenario_dir()),
        QLineEdit::Normal, scenario_name() + tr(" (mine)"), &ok);
    if (ok && !name.trimmed().isEmpty()) save_user_scenario(name);
  });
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
  for (QDockWidget* d : findChildren<QDockWidget*>()) {
    // A dock title is not a mnemonic: "Plugins & parameters" must not read "Plugins _parameters".
    QAction* a = d->toggleViewAction();
    a->setText(QString(d->windowTitle()).replace(QLatin1Char('&'), QStringLiteral("&&")));
    view->addAction(a);
  }
  view->addSeparator();
  QAction* hold = view->addAction(tr("&Hold plot scale"));
  hold->setCheckable(true);
  hold->setShortcut(QKeySequence(Qt::Key_H));
  hold->setToolTip(tr("Keep the plots' value axes (off: autoscale to the visible data)"));
  connect(hold, &QAction::toggled, plots_, &PlotPanel::set_hold_scale);

  QMenu* teleop = menuBar()->addMenu(tr("&Teleop"));
  auto toggle_mode = [this](bool TeleopModes::Params::*field, bool on) {
    TeleopModes::Params p = teleop_->params();
    p.*field = on;
    teleop_->set_params(p);
  };
  lock_t_ = teleop->addAction(tr("Lock &translation"));
  lock_t_->setCheckable(true);
  lock_t_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_T));
  connect(lock_t_, &QAction::toggled, this,
          [toggle_mode](bool on) { toggle_mode(&TeleopModes::Params::lock_translation, on); });
  lock_r_ = teleop->addAction(tr("Lock r&otation"));
  lock_r_->setCheckable(true);
  lock_r_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
  connect(lock_r_, &QAction::toggled, this,
          [toggle_mode](bool on) { toggle_mode(&TeleopModes::Params::lock_rotation, on); });
  auto scale_by = [this](double f) {
    TeleopModes::Params p = teleop_->params();
    p.motion_scale = std::clamp(p.motion_scale * f, 0.01, 10.0);
    teleop_->set_params(p);
  };
  teleop->addAction(tr("Motion scale &down (×0.5)"), QKeySequence(Qt::CTRL | Qt::Key_Minus), this,
                    [scale_by] { scale_by(0.5); });
  teleop->addAction(tr("Motion scale &up (×2)"), QKeySequence(Qt::CTRL | Qt::Key_Plus), this,
                    [scale_by] { scale_by(2.0); });
  teleop->addAction(tr("Motion scale &1:1"), QKeySequence(Qt::CTRL | Qt::Key_0), this, [this] {
    TeleopModes::Params p = teleop_->params();
    p.motion_scale = 1.0;
    teleop_->set_params(p);
  });
  teleop->addSeparator();
  QAction* reg = teleop->addAction(
      tr("&Register alignment here"), QKeySequence(Qt::CTRL | Qt::Key_G), this, [this] {
        if (!teleop_->register_alignment())
          statusBar()->showMessage(tr("Register alignment: start the run first (no "
                                      "stylus or robot pose measured yet)"),
                                   5000);
      });
  reg->setToolTip(teleop_->register_button()->toolTip());

  QMenu* plugins = menuBar()->addMenu(tr("&Plugins"));
  plugins->addAction(tr("&Plugins…"), this, &MainWindow::show_plugins_dialog);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&Keyboard shortcuts…"), QKeySequence(Qt::Key_F1), this,
                  &MainWindow::show_shortcuts_dialog);
  help->addAction(tr("&What is this scenario"), QKeySequence(Qt::SHIFT | Qt::Key_F1), this, [this] {
    teleop_dock_->show();
    teleop_dock_->raise();
  });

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

QString MainWindow::shortcuts_text() const {
  QString html = QStringLiteral("<table cellspacing=4>");
  for (QAction* m : menuBar()->actions()) {
    if (!m->menu()) continue;
    QString rows;
    for (QAction* a : m->menu()->actions()) {
      if (a->isSeparator() || a->menu() || a->shortcut().isEmpty()) continue;
      rows += QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>")
                  .arg(a->shortcut().toString(QKeySequence::NativeText).toHtmlEscaped(),
                       QString(a->text()).remove(QLatin1Char('&')).toHtmlEscaped());
    }
    if (!rows.isEmpty())
      html += QStringLiteral("<tr><td colspan=2><br><i>%1</i></td></tr>")
                  .arg(QString(m->text()).remove(QLatin1Char('&'))) +
              rows;
  }
  html += QStringLiteral(
      "<tr><td colspan=2><br><i>3D view</i></td></tr>"
      "<tr><td><b>left drag / right drag / wheel</b></td><td>orbit / pan / "
      "zoom</td></tr><tr><td><b>wheel on a plot</b></td><td>zoom (turn on Hold "
      "scale to keep it)</td></tr></table>");
  return html;
}

void MainWindow::show_shortcuts_dialog() {
  QDialog dlg(this);
  dlg.setWindowTitle(tr("Keyboard shortcuts"));
  auto* text = new QLabel(shortcuts_text(), &dlg);
  text->setObjectName(QStringLiteral("shortcutsText"));
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, &dlg);
  connect(buttons, &QDialogButtonBox::rejected, &dlg, &QDialog::reject);
  auto* layout = new QVBoxLayout(&dlg);
  layout->addWidget(text);
  layout->addWidget(buttons);
  dlg.exec();
}

bool MainWindow::save_user_scenario(const QString& name) {
  if (!has_scenario_) return false;
  Scenario sc;
  QString error;
  if (!params_->edited(sc, error)) {
    show_error(tr("Scenario not saved"), tr("A parameter is invalid: %1").arg(error));
    return false;
  }
  sc.name = name.trimmed().toStdString();
  sc.teleop = teleop_values(teleop_->params());
  // Relative paths resolve against the scenario's folder, else the resource folder (a default
  // such as robots/ur5e.urdf): written absolute, they still resolve from the user's folder.
  const QDir from(QString::fromStdString(sc.base_dir)), res(resource_dir_);
  const auto absolute = [&](ParamValues& values) {
    for (const auto& [key, value] : values.all()) {
      if (value.type != ParamType::kPath || value.text.empty()) continue;
      const QString t = QString::fromStdString(value.text);
      if (QFileInfo(t).isAbsolute()) continue;
      ParamValue v = value;
      const QString a = from.absoluteFilePath(t);
      v.text = (QFileInfo::exists(a) ? a : res.absoluteFilePath(t)).toStdString();
      values.set(key, v);
    }
  };
  for (PluginSection* ps : {&sc.device, &sc.controller, &sc.feedback, &sc.remote})
    absolute(ps->values);
  for (ParamValues* pv : {&sc.mapping, &sc.filter, &sc.contact, &sc.safety, &sc.faults, &sc.metrics,
                          &sc.transport, &sc.passivity, &sc.teleop})
    absolute(*pv);
  QString base = name.trimmed();
  base.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9._-]+")), QStringLiteral("-"));
  QDir().mkpath(user_scenario_dir());
  const QString path = QDir(user_scenario_dir()).filePath(base + QStringLiteral(".yaml"));
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text) ||
      f.write(QByteArray::fromStdString(to_yaml(sc))) < 0) {
    show_error(tr("Scenario not saved"), tr("%1: %2").arg(path, f.errorString()));
    return false;
  }
  f.close();
  last_error_.clear();
  rebuild_scenario_menu();
  statusBar()->showMessage(tr("Saved %1 (Scenario menu)").arg(path), 8000);
  last_saved_ = path;
  return true;
}

}  // namespace teleop::gui
