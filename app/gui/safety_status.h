#pragma once
/// \file The status-bar text for the safety and link events of one tick (TickRecord::events
/// bits).
#include <QString>
#include <cstdint>

namespace teleop::gui {

/// One line naming the safety and remote-link events in `events` and what the supervisor did (""
/// when none), e.g. "Safety: device fault - rendered force zeroed, reference held; re-engage to
/// continue".
QString safety_event_text(std::uint32_t events, double t);

}  // namespace teleop::gui
