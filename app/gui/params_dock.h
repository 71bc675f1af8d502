#pragma once
/// \file Plugins & parameters: one plugin chooser per pluggable section (device, controller,
/// feedback, remote) and editors generated from the chosen plugin's ParamTable. Apply validates
/// every value (check_value) and hands a complete Scenario to the main window.
#include <QWidget>
#include <functional>
#include <vector>

#include "teleop/engine/registry.h"
#include "teleop/engine/scenario.h"

class QComboBox;
class QFormLayout;
class QLabel;
class QTabWidget;

namespace teleop::gui {

/// Editors for the four plugin sections of a scenario.
class ParamsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ParamsPanel(const BlockRegistry& registry, QWidget* parent = nullptr);
  /// Shows `scenario`'s plugins and values.
  void set_scenario(const Scenario& scenario);
  /// Builds the edited scenario; on an invalid value returns false and sets `error`.
  bool edited(Scenario& out, QString& error) const;
  /// Sets one editor's value by key ("controller.stiffness") from text; for tests.
  bool set_value_text(const QString& section_key, const QString& text);
  /// Shows the outcome of the last apply.
  void show_status(const QString& text, bool error);

 signals:
  /// The user pressed Apply.
  void apply_requested();

 private:
  struct Editor {
    ParamSpec spec;
    std::function<ParamValue()> read;
    std::function<void(const ParamValue&)> write;
    std::function<bool(const QString&)> set_text;
  };
  struct Section {
    BlockKind kind;
    QComboBox* chooser = nullptr;
    QWidget* page = nullptr;
    QFormLayout* form = nullptr;
    std::vector<Editor> editors;
  };
  void rebuild(Section& s, const std::string& plugin, const ParamValues* values);
  PluginSection* section_of(Scenario& sc, BlockKind kind) const;

  const BlockRegistry& registry_;
  Scenario scenario_;
  std::vector<Section> sections_;
  QTabWidget* tabs_;
  QLabel* status_;
};

}  // namespace teleop::gui
