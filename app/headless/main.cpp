// teleop-console: the console's entry point. Headless mode needs QtCore only; the GUI (when
// built) lives in a separate library so that headless runs never load Widgets or OpenGL.
#include <QCommandLineParser>
#include <QCoreApplication>
#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string_view>

#include "headless_run.h"

#ifndef TELEOP_GUI_LIBDIR
#define TELEOP_GUI_LIBDIR "lib/teleop-console"
#endif

namespace {

// GUI mode (no --headless/--list-*/--help/--version, a display present): loads
// <exe dir>/../lib/teleop-console/libteleop-gui.so (a private library, not on the linker path)
// before any QCoreApplication exists and runs it. Returns -1
// (after saying why) when the console should run headless instead.
int run_gui(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--headless" || a.starts_with("--list-") || a == "--help" || a == "-h" ||
        a == "--help-all" || a == "--version" || a == "-v") {
      return -1;
    }
  }
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) return -1;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::string lib =
      (exe.parent_path() / ".." / TELEOP_GUI_LIBDIR / "libteleop-gui.so").string();
  void* handle = dlopen(lib.c_str(), RTLD_NOW | RTLD_LOCAL);
  using Entry = int (*)(int, char**);
  const auto entry = handle ? reinterpret_cast<Entry>(dlsym(handle, "teleop_gui_main")) : nullptr;
  if (!entry) {
    std::fprintf(stderr, "teleop-console: GUI unavailable (%s); running headless\n", dlerror());
    return -1;
  }
  return entry(argc, argv);
}

}  // namespace

int main(int argc, char** argv) {
  if (const int rc = run_gui(argc, argv); rc >= 0) return rc;
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName(QStringLiteral("teleop-console"));
  QCoreApplication::setApplicationVersion(QStringLiteral(TELEOP_VERSION));

  QCommandLineParser cli;
  cli.setApplicationDescription(QStringLiteral(
      "Teleop Console: haptic bilateral teleoperation of admittance-controlled robots.\n"
      "Without --scenario it runs the embedded default scenario (%1).")
                                    .arg(teleop::app::default_scenario_name()));
  cli.addHelpOption();
  cli.addVersionOption();
  const QCommandLineOption headless(QStringLiteral("headless"),
                                    QStringLiteral("Run without a GUI, as fast as possible."));
  const QCommandLineOption scenario(QStringLiteral("scenario"),
      QStringLiteral("Scenario YAML file, or a bare name (no slash, .yaml optional) looked up in "
                     "$XDG_DATA_HOME/teleop-console/scenarios, then the installed scenarios."),
      QStringLiteral("FILE|NAME"));
  const QCommandLineOption out(QStringLiteral("out"),
                               QStringLiteral("Output directory (default: results/<scenario>)."),
                               QStringLiteral("DIR"));
  const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Override the seed."),
                                QStringLiteral("N"));
  const QCommandLineOption duration(QStringLiteral("duration"),
                                    QStringLiteral("Override the duration (s)."),
                                    QStringLiteral("S"));
  const QCommandLineOption set(QStringLiteral("set"),
                               QStringLiteral("Override a scenario key, e.g. controller.stiffness=[500,500,500]. Repeatable."),
                               QStringLiteral("KEY=VALUE"));
  const QCommandLineOption plugin_path(QStringLiteral("plugin-path"),
                                       QStringLiteral("Extra plugin folder. Repeatable."),
                                       QStringLiteral("DIR"));
  const QCommandLineOption list(QStringLiteral("list-plugins"),
                                QStringLiteral("List plugins with their load status and exit."));
  const QCommandLineOption params(QStringLiteral("list-parameters"),
                                  QStringLiteral("Print every scenario key (Markdown) and exit."));
  const QCommandLineOption quiet(QStringLiteral("quiet"), QStringLiteral("Print errors only."));
  cli.addOptions({headless, scenario, out, seed, duration, set, plugin_path, list, params, quiet});
  if (!cli.parse(QCoreApplication::arguments())) {
    std::fprintf(stderr, "teleop-console: error: %s\n(see --help)\n", qPrintable(cli.errorText()));
    return 2;
  }
  if (cli.isSet(QStringLiteral("help"))) cli.showHelp(0);
  if (cli.isSet(QStringLiteral("version"))) {  // help2man format: "name version", then notices
    std::printf("teleop-console %s\nCopyright (C) 2026 The Teleop Console developers.\n", TELEOP_VERSION);
    return 0;
  }
  if (!cli.positionalArguments().isEmpty()) {
    std::fprintf(stderr, "teleop-console: error: unexpected argument '%s' (see --help)\n",
                 qPrintable(cli.positionalArguments().first()));
    return 2;
  }
  if (cli.isSet(list)) return teleop::app::list_plugins(cli.values(plugin_path));
  if (cli.isSet(params)) return teleop::app::print_parameter_reference(cli.values(plugin_path));

  teleop::app::HeadlessOptions opt;
  opt.scenario = cli.value(scenario);
  opt.out_dir = cli.value(out);
  if (cli.isSet(seed)) opt.sets << QStringLiteral("seed=") + cli.value(seed);
  if (cli.isSet(duration)) opt.sets << QStringLiteral("duration=") + cli.value(duration);
  opt.sets << cli.values(set);
  opt.plugin_dirs = cli.values(plugin_path);
  opt.quiet = cli.isSet(quiet);

  return teleop::app::run_headless(opt);
}
