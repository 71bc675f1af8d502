#pragma once
/// \file What the Qt Tests of the GUI share: the GL format the console asks for (set before the
/// QApplication exists, as gui_main.cpp does), a main window shown on the Xvfb screen, scenarios
/// picked from the Scenario menu, and a headless run of the scenario the window has open.
#include <qcustomplot.h>

#include <QAction>
#include <QObject>
#include <QSurfaceFormat>
#include <QTest>

#include "main_window.h"
#include "teleop/engine/scenario.h"
#include "teleop/engine/session.h"
#include "teleop/host/plugin_host.h"

namespace teleop::gui::test {

/// The console's GL format (OSG in Debian is a fixed-function build: a compatibility profile).
inline void use_console_gl_format() {
  QSurfaceFormat f = QSurfaceFormat::defaultFormat();
  f.setProfile(QSurfaceFormat::CompatibilityProfile);
  f.setDepthBufferSize(24);
  QSurfaceFormat::setDefaultFormat(f);
}

/// Base of the GUI's Qt Test classes: QTEST_MAIN calls initMain() before it constructs the
/// QApplication, and the console's GL format is set there.
class GuiTestCase : public QObject {
 public:
  static void initMain() { use_console_gl_format(); }
};

/// Shows `w` and waits until the X server has exposed it; false after Qt Test's timeout.
[[nodiscard]] inline bool show_and_wait(MainWindow& w) {
  w.show();
  return QTest::qWaitForWindowExposed(&w);
}

/// The first Scenario menu action whose text starts with `prefix`; null when none does.
inline QAction* scenario_action(const MainWindow& w, const QString& prefix) {
  for (QAction* a : w.scenario_actions())
    if (a->text().startsWith(prefix)) return a;
  return nullptr;
}

/// Opens the scenario whose menu text starts with `prefix` through its Scenario menu action, as
/// the operator does. "" when it opened, else why not (the window's error).
[[nodiscard]] inline QString open_from_menu(MainWindow& w, const QString& prefix) {
  QAction* a = scenario_action(w, prefix);
  if (!a) return QStringLiteral("no scenario '%1' in the Scenario menu").arg(prefix);
  a->trigger();
  return w.last_error();
}

/// The first graph of `p` whose name starts with `prefix`; null when none does.
inline QCPGraph* graph_named(QCustomPlot* p, const QString& prefix) {
  for (int i = 0; i < p->graphCount(); ++i)
    if (p->graph(i)->name().startsWith(prefix)) return p->graph(i);
  return nullptr;
}

/// A headless Session of the scenario `w` has open, built with the plugins of the console's
/// default search path: the reference the GUI's plots and 3D view are checked against.
class HeadlessRun {
 public:
  explicit HeadlessRun(const MainWindow& w)
      : scenario_(load(w)),
        session_(scenario_, registry_, teleop::host::resource_dir().toStdString()) {}
  teleop::Session& session() { return session_; }

 private:
  teleop::Scenario load(const MainWindow& w) {
    host_.load_all(teleop::host::PluginHost::search_path({}), registry_);
    return teleop::load_scenario(w.current_scenario_path().toStdString(), {}, registry_);
  }
  teleop::host::PluginHost host_;
  teleop::BlockRegistry registry_;
  teleop::Scenario scenario_;
  teleop::Session session_;
};

}  // namespace teleop::gui::test
