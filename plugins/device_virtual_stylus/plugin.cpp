// Thin Qt plugin: forwards to the Qt-free teleop_virtual_stylus library and, in the GUI, offers
// the pad (sdk::GuiPanelPlugin). The plugin object owns the InputState every device it creates
// shares with the pad, so the pad keeps working when the GUI rebuilds the Session.
#include "teleop/sdk/plugin.h"

#include <QObject>
#include <memory>

#include "teleop/virtual_stylus/virtual_stylus.h"
#ifdef TELEOP_VSTYLUS_PANEL
#include "stylus_panel.h"
#include "teleop/sdk/gui_panel.h"
#endif

namespace teleop::vstylus {

#ifdef TELEOP_VSTYLUS_PANEL
/// Qt plugin exposing the `virtual_stylus` device and its pad.
class VirtualStylusPlugin : public QObject, public sdk::DevicePlugin, public sdk::GuiPanelPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID TELEOP_DEVICE_PLUGIN_IID FILE "device_virtual_stylus.json")
  Q_INTERFACES(teleop::sdk::DevicePlugin teleop::sdk::GuiPanelPlugin)
#else
/// Qt plugin exposing the `virtual_stylus` device (built without QtWidgets: no pad).
class VirtualStylusPlugin : public QObject, public sdk::DevicePlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID TELEOP_DEVICE_PLUGIN_IID FILE "device_virtual_stylus.json")
  Q_INTERFACES(teleop::sdk::DevicePlugin)
#endif

 public:
  std::unique_ptr<Device> create(const ParamValues& values,
                                 const BlockContext& ctx) const override {
    return create_device(values, ctx, state_);
  }
#ifdef TELEOP_VSTYLUS_PANEL
  QString panel_title() const override { return tr("Device: virtual stylus"); }
  QWidget* create_panel(QWidget* parent) override { return new StylusPanel(state_, parent); }
#endif

 private:
  std::shared_ptr<InputState> state_ = std::make_shared<InputState>();
};

}  // namespace teleop::vstylus

#include "plugin.moc"
