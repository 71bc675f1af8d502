#include "trial_data.h"

#include <algorithm>
#include <cmath>

#include "csv_table.h"
#include "report_error.h"

namespace teleop::report {

std::vector<Interval> flag_intervals(const std::vector<double>& t, const std::vector<bool>& flag) {
  std::vector<Interval> out;
  bool open = false;
  for (size_t i = 0; i < t.size() && i < flag.size(); ++i) {
    if (flag[i] && !open) {
      out.push_back({t[i], t[i]});
      open = true;
    } else if (flag[i]) {
      out.back().end = t[i];
    } else {
      open = false;
    }
  }
  return out;
}

TrialLog read_trial_log(const std::string& path) {
  const CsvTable csv = CsvTable::read(path, {"t", "f_ee_z", "f_h_x", "f_h_y", "f_h_z", "sat_x",
                                             "sat_y", "sat_z", "E_in", "E_out", "E_obs", "E_diss"});
  if (!csv.has("t")) throw ReportError(path, 1, "the header has no 't' column");
  TrialLog log;
  log.t = csv.numbers("t");
  const auto column = [&](const char* name) {
    return csv.has(name) ? csv.numbers(name) : std::vector<double>{};
  };
  log.f_ee_z = column("f_ee_z");
  log.f_h_x = column("f_h_x");
  log.f_h_y = column("f_h_y");
  log.f_h_z = column("f_h_z");
  log.e_in = column("E_in");
  log.e_out = column("E_out");
  log.e_obs = column("E_obs");
  log.e_diss = column("E_diss");
  std::vector<bool> saturated(log.t.size(), false);
  for (const char* name : {"sat_x", "sat_y", "sat_z"}) {
    const std::vector<double> flag = column(name);
    for (size_t i = 0; i < flag.size(); ++i) saturated[i] = saturated[i] || flag[i] > 0.5;
  }
  log.saturation = flag_intervals(log.t, saturated);
  return log;
}

Strokes read_trace(const std::string& path) {
  const CsvTable csv = CsvTable::read(path, {"t", "x", "y", "normal_force_N"});
  for (const char* name : {"t", "x", "y"}) {
    if (!csv.has(name))
      throw ReportError(path, 1, std::string("the header has no '") + name + "' column");
  }
  std::vector<TracePoint> points;
  for (size_t r = 0; r < csv.row_count(); ++r) {
    TracePoint p{csv.number(r, "t"), csv.number(r, "x"), csv.number(r, "y"),
                 csv.number(r, "normal_force_N")};
    if (!std::isfinite(p.t) || !std::isfinite(p.x) || !std::isfinite(p.y)) {
      throw ReportError(path, csv.line_of(r), "t, x and y must be numbers");
    }
    if (!std::isfinite(p.normal_force)) p.normal_force = 0.0;
    points.push_back(p);
  }
  std::vector<double> steps;
  for (size_t i = 1; i < points.size(); ++i) steps.push_back(points[i].t - points[i - 1].t);
  double period = 0.001;
  if (!steps.empty()) {
    std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2),
                     steps.end());
    period = std::max(period, steps[steps.size() / 2]);
  }
  Strokes strokes;
  for (size_t i = 0; i < points.size(); ++i) {
    if (i == 0 || points[i].t - points[i - 1].t > 1.5 * period) strokes.emplace_back();
    strokes.back().push_back(points[i]);
  }
  return strokes;
}

}  // namespace teleop::report
