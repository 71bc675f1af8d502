// teleop-gui entry point: teleop-console dlopen()s this library in GUI mode and calls
// teleop_gui_main() before any QCoreApplication exists.
#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>
#include <cstdio>
#include <exception>

#include "episode_timeline.h"
#include "main_window.h"
#include "recording_control.h"
#include "teleop/host/run_options.h"
#include "teleop/host/scenario_paths.h"
#include "teleop_gui.h"

namespace {

/// OSG in Debian is a GL2 fixed-function build: ask for a compatibility profile.
void set_default_gl_format() {
  QSurfaceFormat f = QSurfaceFormat::defaultFormat();
  f.setRenderableType(QSurfaceFormat::OpenGL);
  f.setProfile(QSurfaceFormat::CompatibilityProfile);
  f.setDepthBufferSize(24);
  f.setSamples(4);
  QSurfaceFormat::setDefaultFormat(f);
}

}  // namespace

extern "C" int teleop_gui_main(int argc, char** argv) {
  set_default_gl_format();
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("teleop-console"));
  QApplication::setOrganizationName(QStringLiteral("teleop-console"));

  QCommandLineParser cli;
  cli.addHelpOption();
  // As in headless mode (one declaration), so a GUI run and a headless run of the same command
  // line are the same trial; --out and --quiet are accepted and ignored here.
  const teleop::host::RunOptions run;
  const auto& [scenario, seed, duration, set, plugin_path, out, quiet, record] = run;
  run.add_to(cli);
  const teleop::host::GuiOptions gui;
  const auto& [screenshot, run_for, episode, at] = gui;
  gui.add_to(cli);
  if (!cli.parse(QApplication::arguments())) {
    std::fprintf(stderr, "teleop-console: error: %s\n", qPrintable(cli.errorText()));
    return 2;
  }

  teleop::gui::MainWindow window(cli.values(plugin_path));
  window.show();
  const QStringList sets = run.overrides(cli);
  QString scenario_path = cli.value(scenario);
  try {  // a bare name (e.g. "freehand"): the user's folder, then the installed scenarios
    if (cli.isSet(scenario)) scenario_path = teleop::host::resolve_scenario(scenario_path);
  } catch (const std::exception&) {
    // keep the argument: open_scenario() reports the missing file
  }
  const bool loaded = cli.isSet(scenario) ? window.open_scenario(scenario_path, sets)
                                          : window.open_default_scenario(sets);
  if (cli.isSet(episode)) {
    if (!window.open_episode(cli.value(episode))) {
      std::fprintf(stderr, "teleop-console: %s\n", qPrintable(window.last_error()));
      if (cli.isSet(screenshot)) return 2;
    } else {
      window.timeline()->set_index(
          window.timeline()->episode()->index_at(cli.value(at).toDouble()));
    }
  }
  if (cli.isSet(screenshot) && cli.isSet(episode)) {  // the episode as shown, no run
    const QString file = cli.value(screenshot);
    QTimer::singleShot(500, &window, [&window, file] {
      const bool ok = window.grab().save(file, "PNG");
      std::fprintf(stderr, "teleop-console: %s %s\n", ok ? "saved" : "could not save",
                   qPrintable(file));
      QApplication::exit(ok ? 0 : 1);
    });
  } else if (cli.isSet(record) && !cli.isSet(screenshot) && loaded) {
    const QString rec = cli.value(record);
    QTimer::singleShot(0, &window, [&window, rec] { window.start_recording(rec); });
  } else if (cli.isSet(screenshot)) {
    if (!loaded) {
      std::fprintf(stderr, "teleop-console: no scenario loaded: %s\n",
                   qPrintable(window.last_error()));
      return 2;
    }
    const QString file = cli.value(screenshot);
    const double seconds = cli.value(run_for).toDouble();
    const QString rec = cli.value(record);
    QTimer::singleShot(300, &window, [&window, rec] {
      if (!rec.isEmpty()) window.start_recording(rec);
      window.start();
    });
    QTimer::singleShot(300 + static_cast<int>(seconds * 1000), &window, [&window, file] {
      window.pause();
      if (window.recording()) {
        const double capture_ms = window.recorder().mean_capture_ms();
        window.stop_recording();
        std::fprintf(stderr,
                     "teleop-console: %s; frame capture %.2f ms mean; loop overruns %lld (max "
                     "late %.2f ms)\n",
                     qPrintable(window.last_recording_summary()), capture_ms,
                     static_cast<long long>(window.runner().overruns()),
                     window.runner().max_lateness_us() / 1000.0);
      }
      QTimer::singleShot(150, &window, [&window, file] {
        const bool ok = window.grab().save(file, "PNG");
        std::fprintf(stderr, "teleop-console: %s %s\n", ok ? "saved" : "could not save",
                     qPrintable(file));
        QApplication::exit(ok ? 0 : 1);
      });
    });
  }
  return QApplication::exec();
}
