// bench_gui: figures for docs/benchmarks.md. Run under Xvfb:
//   xvfb-run -a -s "-screen 0 1280x800x24" build/default/bin/bench_gui [seconds] [scenario.yaml]
// 1. the control loop paced in real time (RealTimePacer, same thread setup) with no GUI;
// 2. the same scenario in the main window (1280x800) with the 3D view and plots live;
// 3. the 3D view's maximum frame rate (back-to-back repaints) and the plot repaint time.
#include <qcustomplot.h>

#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QSurfaceFormat>
#include <QTest>
#include <atomic>
#include <cstdio>
#include <thread>

#include "loop_runner.h"
#include "main_window.h"
#include "plot_dock.h"
#include "scene_view.h"
#include "teleop/engine/session.h"
#include "teleop/host/plugin_host.h"

using namespace teleop;

namespace {

/// The 3D view's frame rate over 200 back-to-back synchronous repaints (fps).
double max_scene_fps(gui::MainWindow& w) {
  const int n = 200;
  QElapsedTimer r;
  r.start();
  for (int i = 0; i < n; ++i) {
    w.scene()->repaint();
    QApplication::processEvents();
  }
  return n / (r.nsecsElapsed() * 1e-9);
}

}  // namespace

int main(int argc, char** argv) {
  QSurfaceFormat f = QSurfaceFormat::defaultFormat();
  f.setProfile(QSurfaceFormat::CompatibilityProfile);
  f.setDepthBufferSize(24);
  QSurfaceFormat::setDefaultFormat(f);
  QApplication app(argc, argv);
  const double seconds = argc > 1 ? std::atof(argv[1]) : 10.0;

  gui::MainWindow w({});
  w.resize(1280, 800);
  w.show();
  (void)QTest::qWaitForWindowExposed(&w);
  const bool ok =
      argc > 2 ? w.open_scenario(QString::fromLocal8Bit(argv[2])) : w.open_default_scenario();
  if (!ok) {
    std::fprintf(stderr, "bench_gui: no scenario: %s\n", qPrintable(w.last_error()));
    return 2;
  }
  std::printf("scenario: %s, %.0f s per phase, window %dx%d, 3D view %dx%d\n",
              qPrintable(w.scenario_name()), seconds, w.width(), w.height(), w.scene()->width(),
              w.scene()->height());

  // Phase 1: loop alone (GUI idle: nothing drawn, nothing running).
  std::int64_t base_overruns = 0, base_ticks = 0, base_late_us = 0;
  std::string note;
  {
    host::PluginHost host;
    BlockRegistry registry;
    host.load_all(host::PluginHost::search_path({}), registry);
    const Scenario sc = load_scenario(w.current_scenario_path().toStdString(), {}, registry);
    Session session(sc, registry, host::resource_dir().toStdString());
    std::thread t([&] {
      note = gui::make_realtime(80);
      RealTimePacer pacer(sc.rate_hz);
      TickRecord rec;
      const auto n = static_cast<std::int64_t>(seconds * sc.rate_hz);
      for (std::int64_t i = 0; i < n && !session.finished(); ++i) {
        pacer.wait_for_tick(i);
        session.tick(rec);
        base_ticks = i + 1;
      }
      base_overruns = pacer.overruns();
      base_late_us = pacer.max_lateness_ns() / 1000;
    });
    t.join();
  }
  std::printf("loop without GUI : %lld ticks, %lld overruns, max lateness %.2f ms (%s)\n",
              static_cast<long long>(base_ticks), static_cast<long long>(base_overruns),
              base_late_us / 1000.0, note.c_str());

  // Phase 2: the same loop with the GUI live.
  w.reset();
  QTest::qWait(200);
  const std::int64_t frames0 = w.scene()->frames();
  w.start();
  QElapsedTimer timer;
  timer.start();
  while (timer.elapsed() < seconds * 1000) QTest::qWait(50);
  w.pause();
  const double elapsed = timer.elapsed() / 1000.0;
  QTest::qWait(100);
  const double live_fps = (w.scene()->frames() - frames0) / elapsed;
  std::printf(
      "loop with GUI    : %lld ticks, %lld overruns, max lateness %.2f ms; 3D %.1f fps (60 Hz "
      "timer), "
      "plot repaint %.2f ms (30 Hz timer)\n",
      static_cast<long long>(w.runner().ticks()), static_cast<long long>(w.runner().overruns()),
      w.runner().max_lateness_us() / 1000.0, live_fps, w.plots()->mean_replot_ms());
  const double ratio = base_overruns > 0 ? double(w.runner().overruns()) / base_overruns : 0.0;
  std::printf("overrun ratio GUI/no GUI: %s\n",
              base_overruns > 0
                  ? qPrintable(QString::number(ratio, 'f', 2))
                  : qPrintable(QStringLiteral("n/a (no overruns without GUI; %1 with)")
                                   .arg(w.runner().overruns())));

  // Phase 3: maximum 3D frame rate (synchronous repaints) and plot repaint cost.
  std::printf("3D view max      : %.1f fps at %dx%d (back-to-back repaints)\n", max_scene_fps(w),
              w.scene()->width(), w.scene()->height());
  // The 3D view alone at the full 1280x800 window (docks hidden).
  for (QDockWidget* d : w.findChildren<QDockWidget*>()) d->hide();
  QTest::qWait(300);
  std::printf("3D view max      : %.1f fps at %dx%d (docks hidden)\n", max_scene_fps(w),
              w.scene()->width(), w.scene()->height());
  for (QDockWidget* d : w.findChildren<QDockWidget*>()) d->show();
  QTest::qWait(300);
  QElapsedTimer r;
  r.start();
  for (int i = 0; i < 100; ++i) w.plots()->force_plot()->replot(QCustomPlot::rpImmediateRefresh);
  std::printf("force plot       : %.2f ms per immediate replot (%d points/graph)\n",
              r.nsecsElapsed() * 1e-6 / 100, w.plots()->point_count());
  return 0;
}
