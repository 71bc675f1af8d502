// GUI test under Xvfb: open the window, switch scenario through the menu, run ~2 s, pause,
// change a parameter, check the screenshot is a real render and the plots hold data.
#include <qcustomplot.h>

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QSet>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>

#include "main_window.h"
#include "params_dock.h"
#include "plot_dock.h"
#include "scene_view.h"

using teleop::gui::MainWindow;

namespace {
int distinct_colours(const QImage& img, const QRect& r) {
  QSet<QRgb> colours;
  for (int y = r.top(); y <= r.bottom(); y += 2) {
    for (int x = r.left(); x <= r.right(); x += 2) colours.insert(img.pixel(x, y));
  }
  return colours.size();
}
}  // namespace

class GuiTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QSurfaceFormat f = QSurfaceFormat::defaultFormat();
    f.setProfile(QSurfaceFormat::CompatibilityProfile);
    f.setDepthBufferSize(24);
    QSurfaceFormat::setDefaultFormat(f);
  }

  void run_switch_pause_apply() {
    MainWindow w({});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.open_default_scenario());
    QVERIFY(!w.scenario_actions().isEmpty());
    QVERIFY(w.windowTitle().contains(w.scenario_name()));

    // Switch through the Scenario menu (last listed scenario).
    QAction* a = w.scenario_actions().last();
    QVERIFY(!a->shortcut().isEmpty());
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
};

QTEST_MAIN(GuiTest)
#include "test_gui.moc"
