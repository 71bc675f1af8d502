#include "safety_status.h"

#include <QCoreApplication>
#include <QStringList>

#include "teleop/engine/remote_link.h"
#include "teleop/engine/tick_record.h"

namespace teleop::gui {

QString safety_event_text(std::uint32_t events, double t) {
  const auto tr = [](const char* s) { return QCoreApplication::translate("SafetyStatus", s); };
  QStringList parts;
  if (events & kEventSafetyStop)
    parts << tr("protective stop (force limit or F/T fault) - robot held, Reset to continue");
  if (events & kEventDeviceFault)
    parts << tr("device fault or rejected sample - force zeroed, reference held; re-engage");
  if (events & kEventCommandRejected) parts << tr("non-finite command rejected - last one held");
  if (events & kEventPoseLimited) parts << tr("command limited (workspace box or rate)");
  if (events & kEventForceLimited) parts << tr("rendered force limited");
  if (events & kEventSafetyReset) parts << tr("safety faults reset");
  if (events & kEventFaultStart) parts << tr("injected fault started");
  if (events & kEventFaultEnd) parts << tr("injected fault ended");
  if (events & kEventLinkStale) parts << tr("remote link stale - force zeroed, remote holding");
  if (events & kEventLinkStop)
    parts << tr("remote link lost - controlled stop; release the clutch to re-engage");
  if (events & kEventLinkDisconnected) parts << tr("remote disconnected");
  if (events & kEventLinkRestored) parts << tr("remote link restored");
  if (events & kEventLinkBadPacket) parts << tr("bad packet from the remote dropped");
  if (parts.isEmpty()) return {};
  return tr("Safety at t = %1 s: %2 (details in events.jsonl)")
      .arg(t, 0, 'f', 3)
      .arg(parts.join(QStringLiteral("; ")));
}

}  // namespace teleop::gui
