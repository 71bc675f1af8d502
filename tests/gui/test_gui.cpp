// GUI test under Xvfb: open the window, switch scenario through the menu, run ~2 s, pause,
// change a parameter, check the screenshot is a real render and the plots hold data.
#include <qcustomplot.h>

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QPushButton>
#include <QSet>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QWheelEvent>
#include <cmath>

#include "gui_test_util.h"
#include "main_window.h"
#include "params_dock.h"
#include "plot_dock.h"
#include "scene_view.h"
#include "teleop/engine/scenario.h"
#include "teleop/engine/session.h"
#include "teleop/host/plugin_host.h"

using teleop::gui::MainWindow;
using teleop::gui::test::graph_named;
using teleop::gui::test::HeadlessRun;
using teleop::gui::test::open_from_menu;

namespace {
int distinct_colours(const QImage& img, const QRect& r) {
  QSet<QRgb> colours;
  for (int y = r.top(); y <= r.bottom(); y += 2) {
    for (int x = r.left(); x <= r.right(); x += 2) colours.insert(img.pixel(x, y));
  }
  return colours.size();
}
}  // namespace

class GuiTest : public teleop::gui::test::GuiTestCase {
  Q_OBJECT
 private slots:
  void run_switch_pause_apply() {
    MainWindow w({});
    QVERIFY(teleop::gui::test::show_and_wait(w));
    QVERIFY(w.open_default_scenario());
    QVERIFY(!w.scenario_actions().isEmpty());
    QVERIFY(w.windowTitle().contains(w.scenario_name()));

    // Switch through the Scenario menu (the last listed scenario with a Ctrl+N shortcut: the
    // first nine have one).
    QAction* a = nullptr;
    for (QAction* x : w.scenario_actions())
      if (!x->shortcut().isEmpty()) a = x;
    QVERIFY(a);
    a->trigger();
    QVERIFY2(w.last_error().isEmpty(), qPrintable(w.last_error()));
    QVERIFY(w.windowTitle().contains(w.scenario_name()));

    // A broken scenario is refused with file/line/key and the current one stays.
    QTemporaryDir tmp;
    const QString bad = tmp.filePath(QStringLiteral("bad.yaml"));
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("name: bad\nduration: 1\ncontroller:\n  plugin: admittance\n  stifness: [1, 2, 3]\n");
    f.close();
    const QString before = w.scenario_name();
    QVERIFY(!w.open_scenario(bad));
    QVERIFY(w.last_error().contains(QStringLiteral("bad.yaml")));
    QCOMPARE(w.scenario_name(), before);
    for (QWidget* top : QApplication::topLevelWidgets()) {
      if (top != &w && top->isVisible() && top->inherits("QMessageBox")) top->close();
    }

    // Start, run ~2 s, pause.
    w.start_pause_action()->trigger();
    QTest::qWait(2000);
    w.start_pause_action()->trigger();
    QTest::qWait(200);
    QVERIFY2(w.runner().sim_time() > 0.5, qPrintable(QString::number(w.runner().sim_time())));
    QVERIFY(!w.runner().running());
    const double t_paused = w.runner().sim_time();

    // Single step advances one tick.
    w.step_action()->trigger();
    QTest::qWait(100);
    QVERIFY(w.runner().sim_time() > t_paused);

    // An invalid value is refused with a reason; a valid one applies at a tick boundary.
    QVERIFY(w.params()->set_value_text(QStringLiteral("controller.stiffness"),
                                       QStringLiteral("[-5, 500, 500]")));
    QVERIFY(!w.apply_parameters());
    QVERIFY(!w.last_error().isEmpty());
    QVERIFY(w.params()->set_value_text(QStringLiteral("controller.stiffness"),
                                       QStringLiteral("[600, 600, 600]")));
    QVERIFY2(w.apply_parameters(), qPrintable(w.last_error()));
    QTest::qWait(300);
    QVERIFY(w.runner().sim_time() >= t_paused);  // sim time continues after a reconfigure

    // Screenshot: the 3D view is a real render and the plot has data.
    QTest::qWait(200);
    const QImage shot = w.grab().toImage();
    QVERIFY(!shot.isNull());
    const QRect view(w.scene()->mapTo(&w, QPoint(0, 0)), w.scene()->size());
    const int colours = distinct_colours(shot, view.intersected(shot.rect()));
    qInfo("3D view: %d distinct colours, %lld frames", colours,
          static_cast<long long>(w.scene()->frames()));
    QVERIFY2(colours > 50, qPrintable(QString::number(colours)));
    QVERIFY(w.plots()->point_count() > 100);
    const QString png = QDir::temp().filePath(QStringLiteral("teleop-gui-test.png"));
    shot.save(png);
    QVERIFY(w.plots()->export_csv(tmp.filePath(QStringLiteral("plot.csv"))));
    QVERIFY(QFileInfo(tmp.filePath(QStringLiteral("plot.csv"))).size() > 100);
  }

  // Freehand in the GUI (#4, "the contact force flickers"): what the live plot draws must be the
  // headless run of the same scenario and seed, tick for tick (even ticks: 500 Hz drawing).
  void freehand_plot_matches_headless() {
    MainWindow w({});
    QVERIFY(teleop::gui::test::show_and_wait(w));
    QVERIFY(w.open_default_scenario());
    const QString opened = open_from_menu(w, QStringLiteral("freehand"));
    QVERIFY2(opened.isEmpty(), qPrintable(opened));
    w.start();
    QTest::qWait(1500);
    w.pause();  // a pause, two single steps and a resume in the middle of the stroke
    QTest::qWait(100);
    w.step_once();
    w.step_once();
    QTest::qWait(100);
    w.start();
    QTest::qWait(1500);
    w.pause();
    QTest::qWait(200);

    HeadlessRun headless(w);
    teleop::Session& ref = headless.session();
    std::vector<double> f_ref;
    teleop::TickRecord r;
    while (!ref.finished() && ref.ticks_done() < 6000) {
      ref.tick(r);
      f_ref.push_back(r.f_ee[2]);
    }
    QCPGraph* contact = graph_named(w.plots()->force_plot(), QStringLiteral("contact f_ee"));
    QVERIFY(contact);
    int compared = 0, bad = 0, in_contact = 0;
    long long last_tick = -2;
    for (auto it = contact->data()->constBegin(); it != contact->data()->constEnd(); ++it) {
      const long long k = std::llround(it->key * 1000.0);
      QVERIFY(k >= 0 && k < static_cast<long long>(f_ref.size()));
      QCOMPARE(k, last_tick + 2);  // every even tick, none missing or repeated
      last_tick = k;
      ++compared;
      if (it->value < -0.2) ++in_contact;
      if (std::abs(it->value - f_ref[static_cast<size_t>(k)]) > 1e-9) {
        if (bad++ < 5)
          qWarning("t %.3f: plotted %.4f N, headless %.4f N", it->key, it->value,
                   f_ref[static_cast<size_t>(k)]);
      }
    }
    qInfo("freehand: %d plotted points compared (%d in contact), %d differ", compared, in_contact,
          bad);
    QVERIFY(compared > 1000);
    QVERIFY(in_contact > 200);  // the first stroke is on the board from t = 0.98 s
    QCOMPARE(bad, 0);
  }

  // Apply without edits must not change any value, though the boxes show 5 decimals (the arm's
  // start joint angles are multiples of pi, encoder resolutions 5.5e-5 m).
  /// True when `file` names a device plugin this build left out (its SDK was not found).
  static bool needs_unbuilt_plugin(const teleop::host::PluginHost& host,
                                   const teleop::BlockRegistry& registry, const QString& file) {
    try {
      teleop::load_scenario(file.toStdString(), {}, registry);
    } catch (const teleop::ScenarioError& e) {
      for (const auto& r : host.records()) {
        if (!r.built && QString::fromUtf8(e.what()).contains("'" + r.id + "'")) {
          qInfo("skipped %s: %s", qPrintable(file), qPrintable(r.error));
          return true;
        }
      }
    }
    return false;
  }

  void apply_round_trips_exact_values() {
    MainWindow w({});
    QVERIFY(w.open_default_scenario());
    teleop::host::PluginHost host;
    teleop::BlockRegistry registry;
    host.load_all(teleop::host::PluginHost::search_path({}), registry);
    int checked = 0;
    for (const QString& file : w.scenario_files()) {             // opening one rebuilds the menu
      if (needs_unbuilt_plugin(host, registry, file)) continue;  // touch-C without OpenHaptics
      QVERIFY2(w.open_scenario(file), qPrintable(w.last_error()));
      teleop::Scenario edited;
      QString error;
      QVERIFY2(w.params()->edited(edited, error), qPrintable(error));
      const teleop::Scenario loaded =
          teleop::load_scenario(w.current_scenario_path().toStdString(), {}, registry);
      const std::pair<const teleop::PluginSection*, const teleop::PluginSection*> sections[] = {
          {&edited.device, &loaded.device},
          {&edited.controller, &loaded.controller},
          {&edited.feedback, &loaded.feedback},
          {&edited.remote, &loaded.remote}};
      for (const auto& [e, l] : sections) {
        QCOMPARE(e->plugin, l->plugin);
        for (const auto& [key, value] : l->values.all()) {
          QVERIFY2(e->values.contains(key), key.c_str());
          const auto& got = e->values.get(key);
          QVERIFY2(got.numbers == value.numbers && got.text == value.text,
                   qPrintable(QStringLiteral("%1: %2 changed by the editors")
                                  .arg(w.scenario_name(), QString::fromStdString(key))));
          ++checked;
        }
      }
    }
    qInfo("%d parameter values round-tripped exactly", checked);
    QVERIFY(checked > 50);
  }

  // The virtual stylus: its pad appears in the Device dock; E engages, a drag moves p_h, the
  // wheel and S press the tool onto the board, and the pad shows the rendered force.
  void virtual_stylus_pad() {
    MainWindow w({});
    QVERIFY(teleop::gui::test::show_and_wait(w));
    const QString opened = open_from_menu(w, QStringLiteral("virtual-stylus"));
    QVERIFY2(opened.isEmpty(), qPrintable(opened));
    QVERIFY(w.device_dock()->isVisible());
    QWidget* panel = w.device_panel();
    QVERIFY(panel);
    auto* pad = panel->findChild<QWidget*>(QStringLiteral("virtualStylusPad"));
    auto* engage = panel->findChild<QPushButton*>(QStringLiteral("virtualStylusEngage"));
    QVERIFY(pad && engage);
    w.device_dock()->raise();
    w.resizeDocks({w.device_dock()}, {420}, Qt::Vertical);
    QTest::qWait(100);

    w.start();
    QTest::qWait(500);
    const double p_h0 = w.last_record().p_h[1];  // device x -> -y of the robot base
    QVERIFY(!w.last_record().engaged);
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    pad->setFocus();  // as after a click on the pad (a text field would take the E itself)
    QTest::keyClick(pad, Qt::Key_E);   // window-wide shortcut of the Engage button
    QTRY_VERIFY(engage->isChecked());  // a shortcut "animates" the click (~100 ms)

    // Drag 30 px to the right across the pad with the left button held.
    const QPoint c = pad->rect().center();
    QTest::mousePress(pad, Qt::LeftButton, {}, c);
    for (int dx = 2; dx <= 30; dx += 2) {
      QMouseEvent move(QEvent::MouseMove, QPointF(c + QPoint(dx, 0)),
                       pad->mapToGlobal(QPointF(c + QPoint(dx, 0))), Qt::NoButton, Qt::LeftButton,
                       Qt::NoModifier);
      QApplication::sendEvent(pad, &move);
      QTest::qWait(10);
    }
    QTest::mouseRelease(pad, Qt::LeftButton, {}, c + QPoint(30, 0));
    QTest::qWait(1500);
    QVERIFY(w.last_record().engaged);
    const double moved = w.last_record().p_h[1] - p_h0;
    qInfo("p_h moved %.4f m along -y_b after the drag", moved);
    QVERIFY2(moved < -0.005, qPrintable(QString::number(moved)));

    // Press towards the board: 10 wheel notches down on the pad, then S five times.
    for (int i = 0; i < 10; ++i) {
      QWheelEvent wheel(QPointF(c), pad->mapToGlobal(QPointF(c)), QPoint(), QPoint(0, -120),
                        Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
      QApplication::sendEvent(pad, &wheel);
    }
    pad->setFocus();
    for (int i = 0; i < 5; ++i) QTest::keyClick(pad, Qt::Key_S);
    double force = 0.0;
    for (int i = 0; i < 60 && force < 1.0; ++i) {
      QTest::qWait(100);
      const auto& f = w.last_record().f_e;
      force = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    }
    qInfo("contact force %.2f N, contact state %d, rendered |f_h| on the pad %.2f N", force,
          int(w.last_record().contact_state), panel->property("force_norm").toDouble());
    QVERIFY2(force > 1.0, qPrintable(QString::number(force)));
    QVERIFY(w.last_record().contact_state != 0);
    QTest::qWait(300);
    QVERIFY(panel->property("force_norm").toDouble() > 0.05);  // the force display updated
    const QImage shot = w.grab().toImage();
    shot.save(QDir::temp().filePath(QStringLiteral("teleop-gui-virtual-stylus.png")));
    QTest::keyClick(pad, Qt::Key_E);  // E again disengages
    QTRY_VERIFY(!engage->isChecked());
    QTest::qWait(200);
    QVERIFY(!w.last_record().engaged);

    // Clutch: move the stylus back while disengaged (the robot holds), re-engage (no jump), then
    // Apply unchanged parameters: the rebuilt Session replays the input and continues in place.
    const double held = w.last_record().p_h[1];
    QTest::mousePress(pad, Qt::LeftButton, {}, c - QPoint(30, 0));
    QTest::mouseRelease(pad, Qt::LeftButton, {}, c - QPoint(30, 0));
    QTest::qWait(800);
    QVERIFY(std::abs(w.last_record().p_h[1] - held) < 1e-3);
    QTest::keyClick(pad, Qt::Key_E);
    QTRY_VERIFY(engage->isChecked());
    QTest::qWait(500);
    const double before = w.last_record().p_h[1];
    QVERIFY(std::abs(before - held) < 2e-3);
    QVERIFY2(w.apply_parameters(), qPrintable(w.last_error()));
    QTest::qWait(800);
    qInfo("p_h along y_b: held %.4f, re-engaged %.4f, after Apply %.4f", held, before,
          w.last_record().p_h[1]);
    QVERIFY(std::abs(w.last_record().p_h[1] - before) < 2e-3);
    w.pause();
  }
};

QTEST_MAIN(GuiTest)
#include "test_gui.moc"
