#pragma once
/// \file The parts of one trial folder the figures use: time series from log.csv (read by
/// column name) and the chalk strokes from trace.csv. Qt-free.
#include <string>
#include <vector>

namespace teleop::report {

/// A closed time interval [begin, end] (s).
struct Interval {
  double begin = 0, end = 0;
};

/// Columns of log.csv used by the figures; a column absent from the file stays empty.
struct TrialLog {
  std::vector<double> t;                    ///< time (s)
  std::vector<double> f_ee_z;               ///< board-normal end-effector force f_e,z (N)
  std::vector<double> f_h_x, f_h_y, f_h_z;  ///< force rendered on the device, device frame (N)
  std::vector<Interval> saturation;         ///< intervals where any sat_* flag is 1
  /// Passivity energies of the master port (J), present when passivity was on.
  std::vector<double> e_in, e_out, e_obs, e_diss;
};

/// One chalk point in the board-surface frame.
struct TracePoint {
  double t = 0, x = 0, y = 0, normal_force = 0;
};

/// Continuous pieces of chalk contact (trace.csv split at time gaps).
using Strokes = std::vector<std::vector<TracePoint>>;

/// Reads log.csv at `path`. Throws ReportError (file:line) if unreadable or malformed, or if
/// it has no t column.
TrialLog read_trial_log(const std::string& path);

/// Reads trace.csv at `path` and splits it into strokes: a new stroke starts when the time step
/// exceeds 1.5 sampling periods (1.5 ms at 1 kHz; the period is the median time step, so a
/// decimated trace splits the same way). Throws ReportError if unreadable or malformed.
Strokes read_trace(const std::string& path);

/// Merges consecutive samples where `flag` is set into intervals of `t`.
std::vector<Interval> flag_intervals(const std::vector<double>& t, const std::vector<bool>& flag);

}  // namespace teleop::report
