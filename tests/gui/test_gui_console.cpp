// The operator's console (#22), driven as a user does under Xvfb at 1280x800: plots autoscale to
// scenario B's forces (and hold when asked), the parameter editor shows values whole and refuses
// an out-of-range value with the reason on its row, the alignment gate keeps the robot from
// following until the tool is aligned, run-time teleop modes reach the loop, the 3D view shows
// the initial pose before Start, the View menu has no stray mnemonic, my scenarios are saved.
// Screenshots go to $TELEOP_GUI_SHOTS (default: the temp dir) as teleop-console-*.png.
#include <qcustomplot.h>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QHeaderView>
#include <QLineEdit>
#include <QMenuBar>
#include <QPushButton>
#include <QSurfaceFormat>
#include <QTabWidget>
#include <QTest>
#include <QTreeWidget>
#include <cmath>

#include "gui_test_util.h"
#include "loop_plot.h"
#include "main_window.h"
#include "params_dock.h"
#include "plot_dock.h"
#include "scene_view.h"
#include "teleop/engine/scenario.h"
#include "teleop/engine/session.h"
#include "teleop/host/plugin_host.h"
#include "teleop_panel.h"

using teleop::gui::MainWindow;
using teleop::gui::test::graph_named;
using teleop::gui::test::HeadlessRun;
using teleop::gui::test::open_from_menu;

namespace {

QString shot_path(const QString& name) {
  const QString dir = qEnvironmentVariableIsSet("TELEOP_GUI_SHOTS")
                          ? qEnvironmentVariable("TELEOP_GUI_SHOTS")
                          : QDir::tempPath();
  QDir().mkpath(dir);
  return QDir(dir).filePath(QStringLiteral("teleop-console-%1.png").arg(name));
}

void save_shot(MainWindow& w, const QString& name) {
  QTest::qWait(150);
  QVERIFY(w.grab().save(shot_path(name)));
}

// Runs the loop until `done()` or `ms` elapse; true when done.
template <typename F>
bool run_until(F done, int ms) {
  for (int waited = 0; waited < ms; waited += 20) {
    if (done()) return true;
    QTest::qWait(20);
  }
  return done();
}

}  // namespace

class ConsoleTest : public teleop::gui::test::GuiTestCase {
  Q_OBJECT
 private slots:
  // B's contact force reaches far below the old fixed -16 N axis: the autoscaled axis must hold
  // every plotted point of the window, keep the freehand band in view, and stay put on Hold.
  void plots_autoscale_to_scenario_b() {
    MainWindow w({});
    QVERIFY(teleop::gui::test::show_and_wait(w));
    const QString opened = open_from_menu(w, QStringLiteral("B-"));
    QVERIFY2(opened.isEmpty(), qPrintable(opened));
    HeadlessRun headless(w);
    teleop::Session& s = headless.session();
    teleop::TickRecord r;
    while (!s.finished() && s.ticks_done() < 9000) {  // 9 s of B, straight into the plots
      s.tick(r);
      w.plots()->add(r);
    }
    w.plots()->refresh();
    QCPGraph* contact = graph_named(w.plots()->force_plot(), QStringLiteral("contact f_ee"));
    QCPGraph* device = graph_named(w.plots()->force_plot(), QStringLiteral("rendered f_h"));
    QVERIFY(contact && device);
    bool found = false;
    const QCPRange window = w.plots()->force_plot()->xAxis->range();
    QCPRange data = contact->data()->valueRange(found, QCP::sdBoth, window);
    QVERIFY(found);
    bool found2 = false;
    data.expand(device->data()->valueRange(found2, QCP::sdBoth, window));
    const auto [lo, hi] = w.plots()->force_range();
    qInfo("B, window %.1f..%.1f s: data %.2f..%.2f N, axis %.2f..%.2f N", window.lower,
          window.upper, data.lower, data.upper, lo, hi);
    QVERIFY2(data.lower < -20.0, "B's contact force should go well past the old -16 N axis");
    QVERIFY(lo <= data.lower && hi >= data.upper);
    QVERIFY(lo <= -12.16 && hi >= -7.25);  // the freehand band stays in view
    QVERIFY(hi - lo < 1.5 * (std::max(hi, 0.0) - std::min(data.lower, -12.16)) + 2.0);  // snug
    const auto [plo, phi] = w.plots()->position_range();
    QVERIFY(phi > plo);
    save_shot(w, QStringLiteral("B-autoscaled"));

    // Hold scale: a bigger force does not move the axis; releasing it rescales.
    w.plots()->set_hold_scale(true);
    teleop::TickRecord big = r;
    for (int i = 1; i <= 200; ++i) {
      big.tick = r.tick + i;
      big.t = r.t + i * 0.001;
      big.f_ee[2] = -200.0;
      w.plots()->add(big);
    }
    w.plots()->refresh();
    QCOMPARE(w.plots()->force_range().first, lo);
    w.plots()->set_hold_scale(false);
    w.plots()->add(big);
    w.plots()->refresh();
    QVERIFY(w.plots()->force_range().first < -200.0);

    // The wrench tab plots 6 components and the rendered force.
    w.plots()->tabs()->setCurrentIndex(1);
    w.plots()->refresh();
    QTest::qWait(100);
    save_shot(w, QStringLiteral("B-wrench"));
    w.plots()->tabs()->setCurrentIndex(0);
  }

  // The editor: three columns (parameter, value, unit), scalar values shown whole at 1280x800,
  // tooltips from the parameter table, an out-of-range value refused with the reason inline.
  void parameter_editor_is_readable_and_refuses_with_reason() {
    MainWindow w({});
    QVERIFY(teleop::gui::test::show_and_wait(w));
    QVERIFY(w.open_default_scenario());
    QCOMPARE(w.size(), QSize(1280, 800));
    w.params_dock()->raise();
    int scalars = 0;
    auto* section_tabs = w.params()->findChild<QTabWidget*>();
    const teleop::BlockKind kinds[] = {teleop::BlockKind::kDevice, teleop::BlockKind::kController,
                                       teleop::BlockKind::kFeedback, teleop::BlockKind::kRemote};
    for (int k = 3; k >= 0; --k) {  // ends on the device tab
      section_tabs->setCurrentIndex(k);
      QTest::qWait(150);
      save_shot(w, QStringLiteral("parameters-%1").arg(QLatin1String(teleop::to_string(kinds[k]))));
      QTreeWidget* tree = w.params()->tree(kinds[k]);
      QVERIFY(tree);
      QCOMPARE(tree->columnCount(), 3);
      QCOMPARE(tree->headerItem()->text(2), QStringLiteral("Unit"));
      for (int i = 0; i < tree->topLevelItemCount(); ++i) {
        QTreeWidgetItem* it = tree->topLevelItem(i);
        QVERIFY2(!it->toolTip(0).isEmpty(), qPrintable(it->text(0)));
        auto* edit = qobject_cast<QLineEdit*>(tree->itemWidget(it, 1));
        if (!edit || edit->text().contains(QLatin1Char(','))) continue;
        const int need = edit->fontMetrics().horizontalAdvance(edit->text()) + 6;
        QVERIFY2(edit->width() >= need,
                 qPrintable(QStringLiteral("%1 = %2: %3 px for %4 px of text")
                                .arg(it->text(0), edit->text())
                                .arg(edit->width())
                                .arg(need)));
        ++scalars;
      }
    }
    QVERIFY2(scalars > 10, qPrintable(QString::number(scalars)));
    section_tabs->setCurrentIndex(1);  // the controller, where the bad value goes
    const QString key = QStringLiteral("controller.stiffness");
    QVERIFY(w.params()->inline_error(key).isEmpty());
    QVERIFY(w.params()->set_value_text(key, QStringLiteral("-5, 500, 500")));
    const QString reason = w.params()->inline_error(key);
    QVERIFY2(reason.contains(QStringLiteral("outside the range")), qPrintable(reason));
    QVERIFY(!w.apply_parameters());
    QVERIFY2(w.last_error().contains(QStringLiteral("controller.stiffness")) &&
                 w.last_error().contains(QStringLiteral("outside the range")),
             qPrintable(w.last_error()));
    save_shot(w, QStringLiteral("parameter-editor"));
    QVERIFY(w.params()->set_value_text(key, QStringLiteral("abc, 1, 2")));
    QVERIFY(w.params()->inline_error(key).contains(QStringLiteral("not a number")));
    QVERIFY(w.params()->set_value_text(key, QStringLiteral("600, 600, 600")));
    QVERIFY(w.params()->inline_error(key).isEmpty());
    QVERIFY2(w.apply_parameters(), qPrintable(w.last_error()));
  }

  // dVRK-style alignment: with the gate on and the tool turned 90 degrees from the stylus, the
  // engaged operator sees ALIGNING and the robot does not follow; a catch-up rate aligns it and
  // following starts. The state shows in the Teleop panel and as the 3D view's badge.
  void alignment_gate_blocks_following_until_aligned() {
    MainWindow w({});
    QVERIFY(teleop::gui::test::show_and_wait(w));
    QVERIFY(w.open_default_scenario());  // C
    QVERIFY(w.open_scenario(w.current_scenario_path(),
                            {QStringLiteral("teleop.align_tolerance=3"),
                             QStringLiteral("teleop.tool_rotation=[[0,-1,0],[1,0,0],[0,0,1]]")}));
    QVERIFY(w.teleop()->state_text().contains(QStringLiteral("NOT STARTED")));
    QVERIFY(!w.scene()->force_arrow_visible());
    w.start();
    QVERIFY(run_until([&] { return w.last_record().teleop_phase != 0; }, 6000));
    QTest::qWait(800);
    const teleop::TickRecord held = w.last_record();
    QCOMPARE(int(held.teleop_phase), int(teleop::TeleopPhase::kAligning));
    QCOMPARE(int(held.engaged), 0);  // the mapping is not engaged: the robot holds
    QVERIFY(held.align_error > 3.0 * M_PI / 180);
    QVERIFY(w.teleop()->state_text().startsWith(QStringLiteral("ALIGNING")));
    QVERIFY(w.scene()->badge_text().startsWith(QStringLiteral("ALIGNING")));
    save_shot(w, QStringLiteral("aligning"));
    // Still aligning a second later (the operator has not turned the stylus).
    QTest::qWait(1000);
    QCOMPARE(int(w.last_record().teleop_phase), int(teleop::TeleopPhase::kAligning));
    // Catch-up at 180 deg/s: aligned within about 0.5 s of sim time, then following.
    teleop::TeleopModes::Params p = w.teleop()->params();
    p.align_rate = M_PI;
    w.teleop()->set_params(p);
    QVERIFY(run_until([&] { return w.last_record().teleop_phase == 2; }, 4000));
    QTest::qWait(300);
    QCOMPARE(int(w.last_record().engaged), 1);
    QVERIFY(w.teleop()->state_text().startsWith(QStringLiteral("FOLLOWING")));
    QVERIFY(w.scene()->badge_text().startsWith(QStringLiteral("FOLLOWING")));
    w.pause();
  }

  // The default scenario ships with the gate on and a registered tool: the operator follows at
  // once. With a wrong tool_rotation the robot holds; "Register alignment here" (clicked as a
  // user does) takes the poses of now as aligned and following starts without a catch-up.
  void registered_gate_is_on_by_default_and_register_releases_it() {
    MainWindow w({});
    QVERIFY(teleop::gui::test::show_and_wait(w));
    QVERIFY(w.open_default_scenario());  // C
    QCOMPARE(w.teleop()->align_tolerance_box()->value(), 10.0);
    QVERIFY(!w.teleop()->register_button()->isEnabled());  // nothing measured yet
    w.start();
    QVERIFY(run_until([&] { return w.last_record().teleop_phase == 2; }, 6000));
    w.pause();
    QVERIFY(w.open_scenario(w.current_scenario_path(),
                            {QStringLiteral("teleop.tool_rotation=[[0,-1,0],[1,0,0],[0,0,1]]")}));
    w.start();
    QVERIFY(run_until([&] { return w.last_record().teleop_phase == 1; }, 6000));
    QTest::qWait(300);
    QCOMPARE(int(w.last_record().teleop_phase), int(teleop::TeleopPhase::kAligning));
    QVERIFY(w.teleop()->register_button()->isEnabled());
    QTest::mouseClick(w.teleop()->register_button(), Qt::LeftButton);
    QVERIFY(run_until([&] { return w.last_record().teleop_phase == 2; }, 3000));
    QCOMPARE(int(w.last_record().engaged), 1);
    QVERIFY(w.teleop()->state_text().startsWith(QStringLiteral("FOLLOWING")));
    const Eigen::Matrix3d r = w.teleop()->params().tool_rotation.toRotationMatrix();
    QVERIFY((r - Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix()).norm() < 0.05);
    w.pause();
  }

  // Run-time teleop modes go through the loop's command queue: a feedback scale of 0 renders no
  // force; the loop tab collects periods while running.
  void feedback_scale_applies_at_run_time() {
    MainWindow w({});
    QVERIFY(teleop::gui::test::show_and_wait(w));
    QVERIFY(w.open_default_scenario());
    w.start();
    QVERIFY(run_until(
        [&] {
          const auto& f = w.last_record().f_h;
          return std::abs(f[0]) + std::abs(f[1]) + std::abs(f[2]) > 0.05;
        },
        8000));
    w.teleop()->feedback_scale_box()->setValue(0.0);
    QTest::qWait(300);
    for (int i = 0; i < 5; ++i) {
      const auto& f = w.last_record().f_h;
      QCOMPARE(std::abs(f[0]) + std::abs(f[1]) + std::abs(f[2]), 0.0);
      QTest::qWait(50);
    }
    w.plots()->tabs()->setCurrentIndex(2);
    QTest::qWait(500);
    w.pause();
    QVERIFY(w.plots()->loop()->sample_count() > 200);
    QVERIFY(w.plots()->loop()->summary().contains(QStringLiteral("p99")));
    save_shot(w, QStringLiteral("loop"));
  }

  // Before Start the view shows the scenario's initial pose and no force arrow.
  void pre_start_view_is_the_initial_pose() {
    MainWindow w({});
    QVERIFY(teleop::gui::test::show_and_wait(w));
    const QString opened = open_from_menu(w, QStringLiteral("B-"));
    QVERIFY2(opened.isEmpty(), qPrintable(opened));
    HeadlessRun headless(w);
    teleop::TickRecord init;
    headless.session().initial_record(init);
    QVERIFY(init.joint_count > 0);
    QCOMPARE(w.scene()->shown().joint_count, init.joint_count);
    for (int j = 0; j < init.joint_count; ++j)
      QCOMPARE(w.scene()->shown().joints[static_cast<size_t>(j)],
               init.joints[static_cast<size_t>(j)]);
    QVERIFY(!w.scene()->force_arrow_visible());
    save_shot(w, QStringLiteral("B-before-start"));
  }

  // The View menu and the dock tabs show "Parameters" (not "Plugins _parameters"); every shortcut
  // is in the shortcuts dialog; a saved scenario appears in the Scenario menu and loads.
  void menus_shortcuts_and_my_scenarios() {
    MainWindow w({});
    QVERIFY(w.open_default_scenario());
    QAction* dock_action = nullptr;
    for (QAction* m : w.menuBar()->actions()) {
      if (m->text() != QStringLiteral("&View")) continue;
      for (QAction* a : m->menu()->actions())
        if (a->text().contains(QStringLiteral("arameters"))) dock_action = a;
    }
    QVERIFY(dock_action);
    QCOMPARE(dock_action->text(), QStringLiteral("Parameters"));
    for (QDockWidget* d : w.findChildren<QDockWidget*>()) {  // no title is taken as a mnemonic
      QVERIFY2(!d->windowTitle().contains(QLatin1Char('&')), qPrintable(d->windowTitle()));
      QCOMPARE(d->toggleViewAction()->text(), d->windowTitle());
    }
    const QString keys = w.shortcuts_text();
    for (const char* k : {"Space", "Ctrl+R", "Ctrl+T", "Ctrl+L", "F1", "Ctrl+S"})
      QVERIFY2(keys.contains(QLatin1String(k)), k);
    QVERIFY(w.teleop()->findChild<QWidget*>(QStringLiteral("scenarioAbout")));
    QVERIFY(w.save_user_scenario(QStringLiteral("console test mine")));
    QVERIFY(QFile::exists(w.last_saved_scenario()));
    QVERIFY(w.last_saved_scenario().startsWith(MainWindow::user_scenario_dir()));
    const QString opened = open_from_menu(w, QStringLiteral("console-test-mine"));
    QVERIFY2(opened.isEmpty(), qPrintable(opened));
    QCOMPARE(w.scenario_name(), QStringLiteral("console test mine"));
    QFile::remove(w.last_saved_scenario());
  }
};

QTEST_MAIN(ConsoleTest)
#include "test_gui_console.moc"
