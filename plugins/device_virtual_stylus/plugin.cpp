// Thin Qt plugin (QtCore only): forwards to the Qt-free teleop_virtual_stylus library and, in the
// GUI, offers the pad (sdk::GuiPanelPlugin). The pad's widgets live in a separate library that is
// dlopen()ed on the first create_panel() call, so the headless console never loads QtWidgets.
// The plugin object owns the InputState every device it creates shares with the pad, so the pad
// keeps working when the GUI rebuilds the Session.
#include "teleop/sdk/plugin.h"

#include <dlfcn.h>

#include <QObject>
#include <QString>
#include <filesystem>
#include <memory>

#include "teleop/sdk/gui_panel.h"
#include "teleop/virtual_stylus/panel_entry.h"
#include "teleop/virtual_stylus/virtual_stylus.h"

namespace teleop::vstylus {

namespace {
/// The folder of this plugin file (for the pad library next to it).
std::filesystem::path plugin_dir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&plugin_dir), &info) == 0 || !info.dli_fname) return {};
  return std::filesystem::path(info.dli_fname).parent_path();
}
}  // namespace

/// Qt plugin exposing the `virtual_stylus` device and its pad.
class VirtualStylusPlugin : public QObject, public sdk::DevicePlugin, public sdk::GuiPanelPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID TELEOP_DEVICE_PLUGIN_IID FILE "device_virtual_stylus.json")
  Q_INTERFACES(teleop::sdk::DevicePlugin teleop::sdk::GuiPanelPlugin)

 public:
  std::unique_ptr<Device> create(const ParamValues& values,
                                 const BlockContext& ctx) const override {
    return create_device(values, ctx, state_);
  }
  QString panel_title() const override { return tr("Device: virtual stylus"); }
  QWidget* create_panel(QWidget* parent) override {
    const std::string lib = (plugin_dir() / TELEOP_VSTYLUS_PANEL_LIBRARY).lexically_normal();
    void* handle = dlopen(lib.c_str(), RTLD_NOW | RTLD_LOCAL);  // kept loaded: widgets use it
    const auto entry =
        handle
            ? reinterpret_cast<TeleopVstylusCreatePanel>(dlsym(handle, TELEOP_VSTYLUS_PANEL_SYMBOL))
            : nullptr;
    if (!entry) {
      qWarning("virtual_stylus: no pad (%s)", dlerror());
      return nullptr;
    }
    return entry(&state_, parent);
  }

 private:
  std::shared_ptr<InputState> state_ = std::make_shared<InputState>();
};

}  // namespace teleop::vstylus

#include "plugin.moc"
