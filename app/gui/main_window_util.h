#pragma once
/// \file Helpers shared by the main window's files: contact-state names, the plots' set-up from a
/// scenario and the `teleop:` section from the teleop panel's modes.
#include <QString>
#include <cstdint>

#include "teleop/core/teleop_modes.h"
#include "teleop/engine/registry.h"
#include "teleop/engine/scenario.h"

namespace teleop::gui {

class PlotPanel;

/// "no contact", "collision", "penetration", "saturation".
QString contact_name(std::uint8_t contact_state);
/// Configures the plots from the scenario: board normal/point in R_b, the normal in the device
/// frame (R_Hb->Rb transposed), the metrics axis and the freehand figures.
void configure_plots(PlotPanel* plots, const Scenario& sc, const BlockRegistry& registry);
/// The `teleop:` section values of `p` (angles back in degrees), e.g. to save a scenario.
ParamValues teleop_values(const TeleopModes::Params& p);

}  // namespace teleop::gui
