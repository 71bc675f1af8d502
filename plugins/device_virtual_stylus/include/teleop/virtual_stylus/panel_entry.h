#pragma once
/// \file The C entry point of the pad library `libteleop-vstylus-panel.so` (QtWidgets), installed
/// next to the GUI library in lib/teleop-console/. The plugin module (QtCore only) dlopen()s it on
/// the first GuiPanelPlugin::create_panel() call, so the headless console, which loads the plugin
/// but never asks for a panel, never maps QtWidgets.
#include <memory>

#include "teleop/virtual_stylus/input_state.h"

class QWidget;

/// File name of the pad library, relative to the plugin folder.
#define TELEOP_VSTYLUS_PANEL_LIBRARY "../libteleop-vstylus-panel.so"
/// Name of the entry point (`teleop_vstylus_create_panel`).
#define TELEOP_VSTYLUS_PANEL_SYMBOL "teleop_vstylus_create_panel"

extern "C" {
/// Creates the pad for `*state` as a child of `parent` (GUI thread).
QWidget* teleop_vstylus_create_panel(const std::shared_ptr<teleop::vstylus::InputState>* state,
                                     QWidget* parent);
/// Type of teleop_vstylus_create_panel.
using TeleopVstylusCreatePanel = QWidget* (*)(const std::shared_ptr<teleop::vstylus::InputState>*,
                                              QWidget*);
}
