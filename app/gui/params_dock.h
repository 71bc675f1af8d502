#pragma once
/// \file Plugins & parameters: one plugin chooser per pluggable section (device, controller,
/// feedback, remote) and a property table (parameter | value | unit) generated from the chosen
/// plugin's ParamTable, with the table's description, unit and range as tooltips. Values are
/// edited as text (shortest round-trip numbers, "a, b, c" for vectors, rows separated by ";" for
/// matrices); each edit is checked at once (check_value) and an invalid value is shown in red
/// with the reason on the line under it. Apply hands a complete Scenario to the main window.
#include <QWidget>
#include <functional>
#include <vector>

#include "teleop/engine/registry.h"
#include "teleop/engine/scenario.h"

class QComboBox;
class QLabel;
class QTabWidget;
class QTreeWidget;
class QTreeWidgetItem;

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
  /// Sets one editor's value by key ("controller.stiffness") from text, as if typed; for tests.
  bool set_value_text(const QString& section_key, const QString& text);
  /// The reason shown inline under `section_key`'s row ("" when the value is valid).
  QString inline_error(const QString& section_key) const;
  /// True when `section_key`'s row carries the "applies live" mark (ParamSpec::live).
  bool marked_live(const QString& section_key) const;
  /// The status line under the editor (the outcome of the last apply).
  QString status_text() const;
  /// The value text shown for `section_key` ("" when there is no such key).
  QString value_text(const QString& section_key) const;
  /// Shows the outcome of the last apply.
  void show_status(const QString& text, bool error);
  /// The table of section `kind` (for tests and screenshots).
  QTreeWidget* tree(BlockKind kind) const;

 signals:
  /// The user pressed Apply.
  void apply_requested();

 private:
  struct Editor {
    ParamSpec spec;
    std::function<bool(ParamValue&, std::string&)> read;  ///< false + reason when unparsable
    std::function<void(const ParamValue&)> write;
    std::function<bool(const QString&)> set_text;
    std::function<QString()> text;
    QTreeWidgetItem* item = nullptr;
    QTreeWidgetItem* error_item = nullptr;  ///< the inline reason (hidden while valid)
    QWidget* widget = nullptr;
  };
  struct Section {
    BlockKind kind;
    QComboBox* chooser = nullptr;
    QTreeWidget* tree = nullptr;
    QLabel* about = nullptr;
    std::vector<Editor> editors;
  };
  void rebuild(Section& s, const std::string& plugin, const ParamValues* values);
  /// Checks `ed`'s value now and shows or hides its inline reason; returns the reason.
  QString validate(const Section& s, const Editor& ed) const;
  PluginSection* section_of(Scenario& sc, BlockKind kind) const;
  const Editor* find(const QString& key, const Section** section = nullptr) const;

  const BlockRegistry& registry_;
  Scenario scenario_;
  std::vector<Section> sections_;
  QTabWidget* tabs_;
  QLabel* status_;
};

}  // namespace teleop::gui
