#include "main_window_util.h"

#include <cmath>

#include "plot_dock.h"
#include "teleop/core/types.h"
#include "teleop/engine/remote_query.h"

namespace teleop::gui {

QString contact_name(std::uint8_t s) {
  return QString::fromLatin1(to_string(static_cast<ContactState>(s))).replace(u'_', u' ');
}

namespace {

int axis_index(const Scenario& sc) {
  if (sc.metrics.contains("axis")) {
    const std::string& a = sc.metrics.get("axis").text;
    if (a == "x") return 0;
    if (a == "y") return 1;
  }
  return 2;
}

double metric_value(const Scenario& sc, const char* key, double fallback) {
  return sc.metrics.contains(key) && !sc.metrics.get(key).numbers.empty()
             ? sc.metrics.get(key).numbers[0]
             : fallback;
}

}  // namespace

// Configures the plots from the scenario: board normal/point in R_b, the normal in the device
// frame (R_Hb->Rb transposed), the metrics axis and the freehand figures.
void configure_plots(PlotPanel* plots, const Scenario& sc, const BlockRegistry& registry) {
  const SurfacePlane surface = remote_surface(sc, registry).value_or(SurfacePlane{});
  const V3 n = {surface.normal.x(), surface.normal.y(), surface.normal.z()};
  const V3 point = {surface.point.x(), surface.point.y(), surface.point.z()};
  V3 nd = n;
  if (sc.mapping.contains("rotation") && sc.mapping.get("rotation").numbers.size() == 9) {
    const auto& r = sc.mapping.get("rotation").numbers;  // rows of R_Hb->Rb
    for (int c = 0; c < 3; ++c) nd[c] = r[c] * n[0] + r[3 + c] * n[1] + r[6 + c] * n[2];
  }
  plots->configure(axis_index(sc), n, point, nd, metric_value(sc, "human_mean_N", -7.25),
                   metric_value(sc, "human_peak_N", -12.16));
  const bool passivity = sc.passivity.contains("mode") && sc.passivity.text("mode") != "off";
  plots->set_passivity(passivity, passivity ? sc.passivity.scalar("power_scale") : 1.0);
}

ParamValues teleop_values(const TeleopModes::Params& p) {
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  ParamValues v = ParamValues::defaults(TeleopModes::param_table());
  const auto num = [](double x) { return ParamValue{ParamType::kScalar, {x}, {}}; };
  const auto flag = [](bool b) { return ParamValue{ParamType::kBool, {b ? 1.0 : 0.0}, {}}; };
  v.set("motion_scale", num(p.motion_scale));
  v.set("lock_translation", flag(p.lock_translation));
  v.set("lock_rotation", flag(p.lock_rotation));
  v.set("feedback_scale", num(p.feedback_scale));
  v.set("max_feedback_force", num(p.max_feedback_force));
  const auto deg = [&](double rad) { return num(std::round(rad * kDeg * 1e9) / 1e9); };
  v.set("align_tolerance", deg(p.align_tolerance));
  v.set("align_rate", deg(p.align_rate));
  const Mat3 r = p.tool_rotation.toRotationMatrix();
  ParamValue m{ParamType::kMat3, {}, {}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.numbers.push_back(r(i, j));
  v.set("tool_rotation", m);
  return v;
}

}  // namespace teleop::gui
