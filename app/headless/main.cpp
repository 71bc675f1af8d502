// teleop-console: the console's entry point. Headless mode needs QtCore only; the GUI (when
// built) lives in a separate library so that headless runs never load Widgets or OpenGL.
#include <QCommandLineParser>
#include <QCoreApplication>
#include <cstdio>

#include "headless_run.h"

int main(int argc, char** argv) {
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
  const QCommandLineOption scenario(QStringLiteral("scenario"), QStringLiteral("Scenario YAML file."),
                                    QStringLiteral("FILE"));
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
  if (cli.isSet(QStringLiteral("version"))) cli.showVersion();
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

  const bool has_display = qEnvironmentVariableIsSet("DISPLAY") ||
                           qEnvironmentVariableIsSet("WAYLAND_DISPLAY");
  if (!cli.isSet(headless) && has_display && !opt.quiet) {
    std::fprintf(stderr, "teleop-console: the GUI is not built yet; running headless\n");
  }
  return teleop::app::run_headless(opt);
}
