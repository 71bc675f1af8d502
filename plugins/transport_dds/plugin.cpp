// Thin Qt plugin: the `dds` transport, forwarding to app/net's make_dds_link(). Hand-written
// because a transport's create() takes the whole scenario, not a block's parameter values.
#include "teleop/sdk/plugin.h"

#include <QObject>

#include "teleop/net/dds.h"

namespace teleop::net {

/// The "dds" TransportPlugin (metadata generated from dds_transport_info()).
class DdsTransportPlugin : public QObject, public teleop::sdk::TransportPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID TELEOP_TRANSPORT_PLUGIN_IID FILE "transport_dds.json")
  Q_INTERFACES(teleop::sdk::TransportPlugin)

 public:
  /// Opens the link (waits for the remote; throws ScenarioError naming the transport key).
  std::unique_ptr<RemoteLink> create(const Scenario& scenario,
                                     const TransportContext& ctx) const override {
    return make_dds_link(scenario, ctx);
  }
};

}  // namespace teleop::net

#include "plugin.moc"
