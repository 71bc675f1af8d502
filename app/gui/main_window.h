#pragma once
/// \file The operator's main window: scenario menu, simulation controls, 3D view, live plots,
/// plugins & parameters, status bar with the safety banner. Owns the loop thread (LoopRunner)
/// and only talks to the running Session through its command queue.
#include <QMainWindow>
#include <QStringList>
#include <map>
#include <memory>

#include "loop_runner.h"
#include "teleop/engine/registry.h"
#include "teleop/engine/scenario.h"
#include "teleop/host/plugin_host.h"

class QAction;
class QDockWidget;
class QStackedWidget;
class QLabel;
class QMenu;
class QTimer;
class QToolBar;
class QWidget;

namespace teleop::gui {

class PlotPanel;
class ParamsPanel;
class SceneView;
class RecordingControl;
class EpisodeTimeline;
class TeleopPanel;

/// The main window.
class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  /// Loads the plugins from the search path (plus `plugin_dirs`) and builds the UI; no scenario
  /// is loaded yet (call open_scenario() or open_default_scenario()).
  explicit MainWindow(const QStringList& plugin_dirs, QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Stops the run and loads `path` with the `key=value` overrides `sets` (as headless --set;
  /// the command line's --seed/--duration/--set); on failure shows the error (file, line, key) in
  /// a dialog, keeps the current scenario and returns false.
  bool open_scenario(const QString& path, const QStringList& sets = {});
  /// Loads C-virtual-feedback-saturation.yaml when present, otherwise the first scenario.
  bool open_default_scenario(const QStringList& sets = {});
  /// Every scenario file offered in the Scenario menu (installed, then the user's folder).
  QStringList scenario_files() const;
  /// The user's scenario folder ($XDG_DATA_HOME/teleop-console/scenarios).
  static QString user_scenario_dir();

  /// Path of the loaded scenario file ("" when none).
  QString current_scenario_path() const { return scenario_path_; }
  /// Name of the loaded scenario ("" when none).
  QString scenario_name() const;
  /// The Scenario-menu actions for the listed files, in order (Ctrl+1..9 for the first nine).
  QList<QAction*> scenario_actions() const { return scenario_actions_; }
  QAction* start_pause_action() const { return start_pause_; }
  QAction* step_action() const { return step_; }
  QAction* reset_action() const { return reset_; }
  LoopRunner& runner() { return *runner_; }
  PlotPanel* plots() const { return plots_; }
  SceneView* scene() const { return scene_; }
  ParamsPanel* params() const { return params_; }
  /// The Teleop dock's panel (state, run-time modes, limits, scenario description).
  TeleopPanel* teleop() const { return teleop_; }
  QDockWidget* teleop_dock() const { return teleop_dock_; }
  QDockWidget* params_dock() const { return params_dock_; }
  /// Writes the current parameters and teleop modes as `<name>.yaml` in user_scenario_dir() and
  /// lists it in the Scenario menu; false (and the reason) on failure.
  bool save_user_scenario(const QString& name);
  /// The path save_user_scenario() wrote last.
  QString last_saved_scenario() const { return last_saved_; }
  /// Every menu action with a shortcut, as the shortcuts dialog (Help > Keyboard shortcuts)
  /// shows them (HTML).
  QString shortcuts_text() const;
  /// Applies the parameter panel's values at the next tick boundary; false (and the reason in
  /// the panel) when a value is invalid or the blocks reject it.
  bool apply_parameters();
  /// The text of the last load or apply error (for tests).
  QString last_error() const { return last_error_; }
  /// True while the safety banner is shown.
  bool safety_banner_visible() const;
  /// The "Device" dock; it shows the panel of the scenario's device plugin when the plugin
  /// provides one (sdk::GuiPanelPlugin, e.g. the virtual stylus's pad), else it is hidden.
  QDockWidget* device_dock() const { return device_dock_; }
  /// The panel of the current device plugin, or nullptr when it has none.
  QWidget* device_panel() const;
  /// The last tick record drained from the loop (zero before the first).
  const TickRecord& last_record() const { return last_; }

  // Recording (Record menu, docs/recording.md) and episodes (File > Open Episode).
  /// Starts recording the running scenario to `path` (default_episode_path() when empty);
  /// false (and the reason in a dialog and last_error()) on failure.
  bool start_recording(const QString& path = QString());
  /// Finalizes the recording (no-op when none); false on a write error.
  bool stop_recording(const QString& outcome = QStringLiteral("stopped"));
  /// True while recording.
  bool recording() const;
  /// The recording state (file, elapsed time, counters).
  const RecordingControl& recorder() const { return *recording_; }
  /// `<episodes folder>/<scenario>-<yyyyMMdd-HHmmss>.h5`, the folder being
  /// $XDG_DATA_HOME/teleop-console/episodes.
  QString default_episode_path() const;
  /// The Record toolbar/menu action (checkable: checked while recording).
  QAction* record_action() const { return record_; }
  /// The summary of the last finished recording ("episode ... (N ticks, ...)").
  QString last_recording_summary() const { return last_summary_; }
  /// Stops the loop and any recording and opens `path` in the episode timeline; false (and the
  /// reason) when the file is not a readable episode.
  bool open_episode(const QString& path);
  /// Leaves the episode timeline and shows the live scenario again.
  void close_episode();
  /// True while an episode is open.
  bool episode_open() const;
  EpisodeTimeline* timeline() const { return timeline_; }

 public slots:
  void start();
  void pause();
  void toggle_run();
  void step_once();
  void reset();

 private:
  void build_menus();
  void rebuild_scenario_menu();
  void add_recent(const QString& path);
  void drain();
  void update_status();
  void show_plugins_dialog();
  void show_shortcuts_dialog();
  void show_initial_state(const Session& s);
  void show_teleop_state();
  void show_error(const QString& title, const QString& text);
  std::unique_ptr<Session> make_session(const Scenario& sc);
  void update_device_panel(const Scenario& sc);
  void toggle_recording();
  void update_record_indicator();

  host::PluginHost host_;
  BlockRegistry registry_;
  std::unique_ptr<LoopRunner> runner_;
  Scenario scenario_;
  bool has_scenario_ = false;
  QString scenario_path_;
  QString last_error_;
  QString retune_keys_;  ///< the keys of the live retune in flight, for the status
  QString resource_dir_;

  SceneView* scene_ = nullptr;
  PlotPanel* plots_ = nullptr;
  ParamsPanel* params_ = nullptr;
  TeleopPanel* teleop_ = nullptr;
  QDockWidget* teleop_dock_ = nullptr;
  QDockWidget* params_dock_ = nullptr;
  QAction* lock_t_ = nullptr;
  QAction* lock_r_ = nullptr;
  QString last_saved_;
  QDockWidget* device_dock_ = nullptr;
  QStackedWidget* device_stack_ = nullptr;
  std::map<std::string, QWidget*> device_panels_;  // plugin id -> its panel (created once)
  QWidget* banner_ = nullptr;
  QLabel* banner_text_ = nullptr;
  QMenu* scenario_menu_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QList<QAction*> scenario_actions_;
  QAction* start_pause_ = nullptr;
  QAction* step_ = nullptr;
  QAction* reset_ = nullptr;
  QLabel* st_time_ = nullptr;
  QLabel* st_rate_ = nullptr;
  QLabel* st_overruns_ = nullptr;
  QLabel* st_contact_ = nullptr;
  QLabel* st_safety_ = nullptr;
  QLabel* st_note_ = nullptr;
  QTimer* drain_timer_ = nullptr;
  QTimer* plot_timer_ = nullptr;
  std::int64_t last_tick_ = -1;
  TickRecord last_{};
  TickRecord initial_{};  ///< the loaded session's state before its first tick
  bool have_last_ = false;
  bool safety_latched_ = false;
  std::unique_ptr<RecordingControl> recording_;
  EpisodeTimeline* timeline_ = nullptr;
  QToolBar* timeline_bar_ = nullptr;
  QAction* record_ = nullptr;
  QAction* record_images_ = nullptr;
  QLabel* st_rec_ = nullptr;
  QLabel* st_peer_ = nullptr;  ///< who is on the other side of a network link (docs/network.md)
  QString last_summary_;
};

}  // namespace teleop::gui
