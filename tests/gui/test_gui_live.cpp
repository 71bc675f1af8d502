// Parameters at a tick boundary (#18), driven as a user does under Xvfb: the parameter editor
// marks the live keys; Apply of a live key (K_P, K_h) swaps it in while the run goes on (no
// replay: same session, time keeps running) and says "Applied live at t = ..."; Apply of a key
// that is not live rebuilds as before and says which key; a bad value is refused naming it.
#include <QAction>
#include <QTest>

#include "gui_test_util.h"
#include "main_window.h"
#include "params_dock.h"

using teleop::gui::MainWindow;

class GuiLiveTest : public teleop::gui::test::GuiTestCase {
  Q_OBJECT

 private slots:
  void live_keys_apply_without_a_rebuild() {
    MainWindow w({});
    QVERIFY(teleop::gui::test::show_and_wait(w));
    QVERIFY(w.open_default_scenario());  // C: admittance + virtual spring-damper
    teleop::gui::ParamsPanel* params = w.params();
    QVERIFY(params->marked_live(QStringLiteral("controller.stiffness")));
    QVERIFY(params->marked_live(QStringLiteral("controller.saturation.threshold")));
    QVERIFY(params->marked_live(QStringLiteral("feedback.stiffness")));
    QVERIFY(!params->marked_live(QStringLiteral("controller.tool.mass")));
    QVERIFY(!params->value_text(QStringLiteral("controller.tool.mass")).isEmpty());

    w.start_pause_action()->trigger();
    QTRY_VERIFY(w.runner().sim_time() > 0.5);
    const int generation = w.runner().generation();

    // Live: K_P and K_h at the next tick boundary, the same session goes on.
    QVERIFY(params->set_value_text(QStringLiteral("controller.stiffness"),
                                   QStringLiteral("600, 600, 600")));
    QVERIFY(params->set_value_text(QStringLiteral("feedback.stiffness"),
                                   QStringLiteral("100, 100, 100")));
    const double t_apply = w.runner().sim_time();
    QVERIFY2(w.apply_parameters(), qPrintable(w.last_error()));
    QTRY_VERIFY2(params->status_text().startsWith(QStringLiteral("Applied live at t = ")),
                 qPrintable(params->status_text()));
    qInfo("%s", qPrintable(params->status_text()));
    QVERIFY(params->status_text().contains(QStringLiteral(
        "controller.stiffness = [600, 600, 600]; feedback.stiffness = [100, 100, 100]")));
    const double t_live = params->status_text().section(QLatin1Char(' '), 5, 5).toDouble();
    QVERIFY2(t_live >= t_apply, qPrintable(params->status_text()));  // no replay from t = 0
    QCOMPARE(w.runner().generation(), generation);                   // no new session
    QCOMPARE(w.runner().retunes_refused(), 0);
    QTRY_VERIFY(w.last_record().t > t_live + 0.2);  // time keeps running

    // A bad value: refused with the key named, the run goes on untouched.
    QVERIFY(params->set_value_text(QStringLiteral("controller.stiffness"),
                                   QStringLiteral("-5, 600, 600")));
    QVERIFY(!w.apply_parameters());
    QVERIFY2(w.last_error().contains(QStringLiteral("controller.stiffness")),
             qPrintable(w.last_error()));
    QCOMPARE(w.runner().generation(), generation);
    QVERIFY(params->set_value_text(QStringLiteral("controller.stiffness"),
                                   QStringLiteral("600, 600, 600")));

    // Not live: the session is rebuilt and replayed as before, and the status says why.
    QVERIFY(params->set_value_text(QStringLiteral("controller.tool.mass"), QStringLiteral("0.2")));
    QVERIFY2(w.apply_parameters(), qPrintable(w.last_error()));
    QVERIFY2(params->status_text().startsWith(QStringLiteral("Rebuilt")) &&
                 params->status_text().contains(
                     QStringLiteral("key 'controller.tool.mass' is not live")),
             qPrintable(params->status_text()));
    QTRY_VERIFY(w.runner().generation() > generation);
    w.pause();
  }
};

QTEST_MAIN(GuiLiveTest)
#include "test_gui_live.moc"
