// Entry point of the pad library (QtWidgets), dlopen()ed by the plugin only when the GUI asks for
// the panel, so loading the plugin in the headless console never loads QtWidgets.
#include "teleop/virtual_stylus/panel_entry.h"

#include <memory>

#include "stylus_panel.h"

extern "C" QWidget* teleop_vstylus_create_panel(
    const std::shared_ptr<teleop::vstylus::InputState>* state, QWidget* parent) {
  return new teleop::vstylus::StylusPanel(*state, parent);
}
