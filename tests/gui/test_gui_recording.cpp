// GUI recording and the episode timeline under Xvfb (docs/recording.md, issue 8): record ~1.5 s
// from the Record action, check the file with python3-h5py (ACT layout + camera frames), then open
// it with File > Open Episode and move the timeline: the 3D view and the plots follow the
// recorded data at that tick.
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QProcess>
#include <QSignalSpy>
#include <QSlider>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>

#include "episode_timeline.h"
#include "gui_test_util.h"
#include "main_window.h"
#include "plot_dock.h"
#include "recording_control.h"
#include "scene_view.h"
#include "teleop/recording/episode_reader.h"

using teleop::gui::MainWindow;

class GuiRecordingTest : public teleop::gui::test::GuiTestCase {
  Q_OBJECT
 private slots:
  void initTestCase() { QVERIFY(tmp_.isValid()); }

  void record_from_gui_then_scrub_the_episode() {
    MainWindow w({});
    QVERIFY(teleop::gui::test::show_and_wait(w));
    QVERIFY2(w.open_scenario(QStringLiteral(TELEOP_SOURCE_SCENARIO_DIR "/ideal-wall-demo.yaml")),
             qPrintable(w.last_error()));

    // Record ~1.5 s through the toolbar/menu action (default file name), then stop.
    QVERIFY(w.default_episode_path().endsWith(QStringLiteral(".h5")));
    QVERIFY(QFileInfo(w.default_episode_path())
                .fileName()
                .startsWith(QStringLiteral("ideal-wall-demo-")));
    // The stylus touches the wall at t = 2.6 s: record from 2.3 s to 3.8 s (sim time).
    w.start_pause_action()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(w.runner().sim_time() > 2.3, 15000);
    const QString file = tmp_.filePath(QStringLiteral("gui.h5"));
    QVERIFY2(w.start_recording(file), qPrintable(w.last_error()));
    QVERIFY(w.recording());
    QVERIFY(w.record_action()->isChecked());
    QTRY_VERIFY_WITH_TIMEOUT(w.runner().sim_time() > 3.8, 15000);
    auto* indicator = w.findChild<QLabel*>(QStringLiteral("recordIndicator"));
    QVERIFY(indicator != nullptr);
    QVERIFY(indicator->isVisible());
    QVERIFY2(indicator->text().contains(QStringLiteral("REC")) &&
                 indicator->text().contains(QStringLiteral("gui.h5")),
             qPrintable(indicator->text()));
    w.grab().save(QDir::temp().filePath(QStringLiteral("teleop-gui-recording.png")));
    const double capture_ms = w.recorder().mean_capture_ms();
    w.record_action()->trigger();  // stop
    QVERIFY(!w.recording());
    QVERIFY(!indicator->isVisible());
    w.start_pause_action()->trigger();  // pause
    qInfo("%s; mean frame capture %.2f ms; loop overruns %lld",
          qPrintable(w.last_recording_summary()), capture_ms,
          static_cast<long long>(w.runner().overruns()));
    QVERIFY(w.last_recording_summary().contains(QStringLiteral("frames")));

    // The same h5py checks as a headless recording, plus the camera frames.
    QProcess py;
    py.start(
        QStringLiteral("/usr/bin/python3"),
        {QStringLiteral(TELEOP_CHECK_EPISODE), file, QStringLiteral("--gui"),
         QStringLiteral("--images"),
         QStringLiteral("%1x%2").arg(teleop::gui::kCameraWidth).arg(teleop::gui::kCameraHeight)});
    QVERIFY(py.waitForFinished(60000));
    const QString out = QString::fromUtf8(py.readAllStandardOutput() + py.readAllStandardError());
    qInfo("%s", qPrintable(out.trimmed()));
    QVERIFY2(py.exitCode() == 0, qPrintable(out));

    // Open it in the timeline: the loop is stopped, scene and plots follow the slider.
    const teleop::recording::EpisodeReader ep(file.toStdString());
    QVERIFY(ep.size() > 1000);
    QVERIFY(w.open_episode(file));
    QVERIFY(w.episode_open());
    QVERIFY(w.timeline()->isVisibleTo(&w));
    QVERIFY(!w.runner().running());
    const std::int64_t ticks_before = w.runner().ticks();
    for (size_t i : {ep.size() - 1, ep.size() / 2, size_t{10}, ep.size() * 3 / 4}) {
      w.timeline()->slider()->setValue(static_cast<int>(i));  // as dragging the slider
      QCOMPARE(w.timeline()->index(), i);
      const teleop::TickRecord want = ep.record(i);
      const teleop::TickRecord& shown = w.scene()->shown();
      QCOMPARE(shown.tick, want.tick);
      QCOMPARE(shown.p_ee, want.p_ee);
      QCOMPARE(shown.p_h, want.p_h);
      QCOMPARE(shown.joint_count, want.joint_count);
      QCOMPARE(w.plots()->last_time(), want.t);  // the plot window ends at that time
      QVERIFY(w.plots()->point_count() > 0);
    }
    // The trace up to a time is the same whether reached going forward or going back.
    w.timeline()->set_index(ep.size() - 1);
    const size_t full = w.scene()->trace_size();
    w.timeline()->set_index(0);
    w.timeline()->set_index(ep.size() / 2);
    const size_t forward = w.scene()->trace_size();
    w.timeline()->set_index(ep.size() - 1);
    w.timeline()->set_index(ep.size() / 2);
    QCOMPARE(w.scene()->trace_size(), forward);
    QVERIFY(full > 0 && forward <= full);

    // Play advances in real time; the live loop does not run.
    w.timeline()->set_index(0);
    w.timeline()->set_playing(true);
    QTest::qWait(600);
    w.timeline()->set_playing(false);
    QVERIFY2(w.timeline()->index() > 100, qPrintable(QString::number(w.timeline()->index())));
    QCOMPARE(w.runner().ticks(), ticks_before);
    QTest::qWait(100);
    w.grab().save(QDir::temp().filePath(QStringLiteral("teleop-episode-timeline.png")));

    // A file that is not an episode is refused with its name; closing returns to the live view.
    const QString bad = tmp_.filePath(QStringLiteral("not_an_episode.h5"));
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("nope\n");
    f.close();
    QVERIFY(!w.open_episode(bad));
    QVERIFY(w.last_error().contains(QStringLiteral("not_an_episode.h5")));
    for (QWidget* top : QApplication::topLevelWidgets()) {
      if (top != &w && top->isVisible() && top->inherits("QMessageBox")) top->close();
    }
    QVERIFY(w.episode_open());  // the open episode stays
    w.close_episode();
    QVERIFY(!w.episode_open());
    QVERIFY(!w.timeline()->isVisibleTo(&w));
  }

  void switching_scenario_finalizes_the_recording() {
    MainWindow w({});
    QVERIFY(teleop::gui::test::show_and_wait(w));
    QVERIFY2(w.open_scenario(QStringLiteral(TELEOP_SOURCE_SCENARIO_DIR "/ideal-wall-demo.yaml")),
             qPrintable(w.last_error()));
    const QString file = tmp_.filePath(QStringLiteral("switch.h5"));
    w.start_pause_action()->trigger();
    QVERIFY(w.start_recording(file));
    QTest::qWait(500);
    QVERIFY2(w.open_scenario(QStringLiteral(TELEOP_SOURCE_SCENARIO_DIR "/ideal-wall-demo.yaml")),
             qPrintable(w.last_error()));
    QVERIFY(!w.recording());
    const teleop::recording::EpisodeReader ep(file.toStdString());
    QVERIFY(ep.complete());
    QVERIFY(ep.size() > 100);
  }

 private:
  QTemporaryDir tmp_;
};

QTEST_MAIN(GuiRecordingTest)
#include "test_gui_recording.moc"
