#pragma once
/// \file Writes a run's output directory: log.csv (one row per tick), trace.csv (chalk trace),
/// events.jsonl, metrics.json and scenario.resolved.yaml. CSV numbers are SI values in fixed
/// point with 9 decimals (1e-9 resolution, trailing zeros trimmed; larger magnitudes in
/// shortest round-trip form), so logs are byte-identical across runs with the same inputs.
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "teleop/engine/handwriting.h"
#include "teleop/engine/session.h"
#include "teleop/engine/tick_fields.h"
#include "teleop/engine/tick_record.h"

namespace teleop {

/// `s` as a JSON string literal: quotes and backslashes escaped, control characters as \u00XX
/// (a newline as \n with `short_newline`, as the batch tables write it).
std::string json_quote(const std::string& s, bool short_newline = false);

/// Formats `x` for the CSV logs into `out` (at least 32 bytes); returns the length.
size_t format_log_number(double x, char* out) noexcept;

/// Buffered writer of a CSV file (flushes every 1 MiB and on close).
class CsvFile {
 public:
  /// Opens `path` for writing and writes `header` + newline; throws std::runtime_error.
  CsvFile(const std::string& path, const std::string& header);
  ~CsvFile();
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;
  /// Appends one number followed by ',' (or '\n' when `last`).
  void number(double x, bool last = false) noexcept;
  void integer(long long x, bool last = false) noexcept;
  /// Writes the buffer out and closes; throws std::runtime_error on a write error.
  void close();

 private:
  void flush_if_full() noexcept;
  std::string path_;
  std::FILE* f_ = nullptr;
  std::vector<char> buf_;
  size_t used_ = 0;
  bool failed_ = false;
};

/// Minimum normal force for a tick to count as written chalk (N).
inline constexpr double kTraceForceThreshold = 0.2;

/// Receives every tick a RunWriter writes, on the same (writer) thread, e.g. the HDF5 episode
/// recorder. add() must not throw; it may do I/O (it never runs on the loop thread).
class TickSink {
 public:
  virtual ~TickSink() = default;
  /// One tick, in order.
  virtual void add(const TickRecord& r) noexcept = 0;
};

/// What a RunWriter keeps of the per-tick streams (log.csv, trace.csv).
struct LogOptions {
  /// 1: every tick. n > 1: only ticks 0, n, 2n, ... (the control rate divided by n; a trace row
  /// is written on those ticks when the chalk writes). The metrics, events and attached sinks
  /// still see every tick, so metrics.json does not change.
  int decimation = 1;
};

/// One entry of metrics.json: its key, its value as written, and the value as a number when it
/// is one (nullopt for JSON null, i.e. a non-finite figure). An object (`traits`) has members.
struct RunMetric {
  std::string key;
  std::string json;                ///< the value's JSON text
  std::optional<double> number;    ///< numeric entries: the value (nullopt when null)
  bool numeric = false;            ///< a number or null (not text, not an object)
  std::vector<RunMetric> members;  ///< an object's entries (numeric), in order
};

/// The entries of metrics.json, in order.
using RunMetrics = std::vector<RunMetric>;

/// Streams TickRecords into the output directory of one run.
class RunWriter {
 public:
  /// One log.csv cell: component `component` of a TickRecord field.
  struct LogCell {
    const TickField* field;
    size_t component;
  };
  /// Creates `out_dir` (and parents) and opens the files; throws std::runtime_error.
  RunWriter(const std::string& out_dir, const Scenario& scenario, LogOptions options = {});
  /// Appends one tick.
  void add(const TickRecord& r) noexcept;
  /// Writes events.jsonl and metrics.json, closes the CSVs. Throws std::runtime_error.
  void finish(const Session& session, double wall_seconds);
  /// What finish() wrote to metrics.json (notes included); empty before finish().
  const RunMetrics& metrics() const { return metrics_; }
  const std::string& out_dir() const { return dir_; }
  /// Forwards every later tick to `sink` too (nullptr: none); `sink` must outlive the run.
  void attach(TickSink* sink) noexcept { sink_ = sink; }
  /// Adds `"key": "text"` to metrics.json and a `{"kind": key, "action": text}` line at the top
  /// of events.jsonl (e.g. that the operator side is open loop). Call before finish().
  void annotate(const std::string& key, const std::string& text);

 private:
  std::string dir_;
  int decimation_ = 1;          ///< LogOptions::decimation
  long long ticks_ = 0;         ///< ticks added so far
  std::vector<LogCell> cells_;  ///< the cells of a log.csv row, in column order
  CsvFile log_;
  CsvFile trace_;
  HandwritingRecorder handwriting_;
  TickSink* sink_ = nullptr;
  std::vector<std::pair<std::string, std::string>> notes_;
  RunMetrics metrics_;
};

/// Column names of log.csv, in order: the TickRecord fields (tick_fields.h) marked kInLog, then
/// the kInLogPassivity ones when `passivity`, then the kInLogTank ones when `tank`.
std::vector<std::string> log_columns(bool passivity = false, bool tank = false);

/// A numeric entry: `format_double(x)`, or `null` when `x` is not finite.
RunMetric metric_number(const std::string& key, double x);

/// The run's metrics (what metrics.json holds, without RunWriter::annotate() notes); the hw_*
/// handwriting figures are included when `hw` is given and available.
RunMetrics run_metrics(const Session& session, double wall_seconds,
                       const HandwritingSummary* hw = nullptr);

/// metrics.json text of `metrics`: one `"key": value` line per entry.
std::string metrics_json(const RunMetrics& metrics);

}  // namespace teleop
