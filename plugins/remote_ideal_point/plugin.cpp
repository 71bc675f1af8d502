// Thin Qt plugin around teleop_ideal_point.
#include <QObject>

#include "teleop/ideal_point/ideal_point.h"
#include "teleop/sdk/plugin.h"

class IdealPointPlugin : public QObject, public teleop::sdk::RemotePlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID TELEOP_REMOTE_PLUGIN_IID FILE "remote_ideal_point.json")
  Q_INTERFACES(teleop::sdk::RemotePlugin)

 public:
  std::unique_ptr<teleop::Remote> create(const teleop::ParamValues& values,
                                         const teleop::BlockContext& ctx) const override {
    return teleop::ideal_point::make_remote(values, ctx);
  }
};

#include "plugin.moc"
