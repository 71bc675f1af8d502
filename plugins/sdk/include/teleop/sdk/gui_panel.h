#pragma once
/// \file Optional GUI extension of a plugin (QtWidgets side of the SDK). A plugin object that
/// implements one of the block interfaces of plugin.h may also implement GuiPanelPlugin; the GUI
/// finds it with qobject_cast on the loaded instance and, when the scenario's block comes from
/// that plugin, shows the panel in a dock. The headless console never calls it, so a plugin must
/// not create widgets anywhere else (not in its constructor, not in a block factory).
///
/// This header needs QtCore only (QWidget is only declared), and so does the plugin module: keep
/// the widget code in a separate library linked with the CMake target teleop_plugin_sdk_gui
/// (QtWidgets) that create_panel() dlopen()s on first use, so the headless console never maps
/// QtWidgets (plugins/device_virtual_stylus does this).
#include <QString>
#include <QtPlugin>

class QWidget;

namespace teleop::sdk {

/// A panel a plugin offers to the operator GUI (e.g. the virtual stylus's mouse pad).
class GuiPanelPlugin {
 public:
  virtual ~GuiPanelPlugin() = default;
  /// Title of the dock that shows the panel (e.g. "Device").
  virtual QString panel_title() const = 0;
  /// Creates the panel on the GUI thread, once per GUI; `parent` takes ownership. It talks to the
  /// plugin's blocks only through lock-free state the plugin owns (never a lock on the tick path).
  virtual QWidget* create_panel(QWidget* parent) = 0;
};

}  // namespace teleop::sdk

#define TELEOP_GUI_PANEL_IID "org.teleop-console.GuiPanelPlugin/1"

Q_DECLARE_INTERFACE(teleop::sdk::GuiPanelPlugin, TELEOP_GUI_PANEL_IID)
