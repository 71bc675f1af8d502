#include "batch_results.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "teleop/engine/run_writer.h"

namespace teleop::app {

namespace {

double parse_double(const std::string& t) {  // locale-independent
  double x = 0.0;
  const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), x);
  if (ec != std::errc() || p != t.data() + t.size()) throw std::invalid_argument("bad number");
  return x;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

template <typename Row>
std::vector<Row> parse_rows(const std::string& text, const std::string& name,
                            const std::string& header_start, size_t min_cells,
                            Row (*make)(const std::vector<std::string>&)) {
  std::vector<Row> rows;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (n == 1) {
      if (line.rfind(header_start, 0) != 0) {
        throw std::runtime_error(name + ":1: expected a header starting '" + header_start + "'");
      }
      continue;
    }
    if (line.empty()) continue;
    const auto cells = split_csv_line(line);
    try {
      if (cells.size() < min_cells) throw std::invalid_argument("too few columns");
      rows.push_back(make(cells));
    } catch (const std::exception& e) {
      throw std::runtime_error(name + ":" + std::to_string(n) + ": malformed row (" + e.what() +
                               ")");
    }
  }
  if (n == 0) throw std::runtime_error(name + ": empty file");
  return rows;
}

}  // namespace

const std::vector<std::string>& excluded_metric_keys() {
  static const std::vector<std::string> keys = {"seed", "wall_seconds", "real_time_factor",
                                                "human_mean_N", "human_peak_N"};
  return keys;
}

std::vector<MetricEntry> metric_entries(const RunMetrics& metrics) {
  std::vector<MetricEntry> out;
  const auto& ex = excluded_metric_keys();
  const auto add = [&](const std::string& key, const RunMetric& m) {
    if (m.numeric && std::find(ex.begin(), ex.end(), key) == ex.end())
      out.emplace_back(key, m.number);
  };
  for (const RunMetric& m : metrics) {
    add(m.key, m);
    for (const RunMetric& member : m.members) add(m.key + "." + member.key, member);
  }
  return out;
}

void sort_results(std::vector<TrialResult>& results) {
  std::stable_sort(results.begin(), results.end(), [](const TrialResult& a, const TrialResult& b) {
    if (a.point != b.point) return a.point < b.point;
    return a.scenario_index != b.scenario_index ? a.scenario_index < b.scenario_index
                                                : a.seed < b.seed;
  });
}

std::vector<std::string> metric_columns(const std::vector<TrialResult>& results) {
  std::vector<std::string> cols;
  std::set<std::string> seen;
  for (const auto& r : results) {
    for (const auto& [k, v] : r.metrics) {
      if (seen.insert(k).second) cols.push_back(k);
    }
  }
  return cols;
}

std::string format_number(std::optional<double> x) {
  if (!x || !std::isfinite(*x)) return {};
  char buf[40];
  return std::string(buf, format_log_number(*x, buf));
}

std::string results_csv(const std::vector<TrialResult>& results, const Sweep& sweep) {
  const auto cols = metric_columns(results);
  std::string s = "scenario,trial,seed,outcome";
  if (sweep.active()) {
    s += ",point";
    for (const auto& k : sweep.keys) s += "," + csv_cell(k);
  }
  for (const auto& c : cols) s += "," + c;
  s += "\n";
  for (const auto& r : results) {
    s +=
        r.scenario + "," + std::to_string(r.trial) + "," + std::to_string(r.seed) + "," + r.outcome;
    if (sweep.active()) {
      s += "," + std::to_string(r.point);
      for (const auto& v : sweep.points.at(static_cast<size_t>(r.point))) s += "," + csv_cell(v);
    }
    for (const auto& c : cols) {
      const auto it = std::find_if(r.metrics.begin(), r.metrics.end(),
                                   [&](const MetricEntry& m) { return m.first == c; });
      s += "," + (it == r.metrics.end() ? std::string() : format_number(it->second));
    }
    s += "\n";
  }
  return s;
}

std::string timing_csv(const std::vector<TrialResult>& results, const Sweep& sweep) {
  std::string s =
      sweep.active() ? "scenario,point,seed,wall_seconds\n" : "scenario,seed,wall_seconds\n";
  for (const auto& r : results) {
    s += r.scenario + "," + (sweep.active() ? std::to_string(r.point) + "," : "") +
         std::to_string(r.seed) + "," + format_number(r.wall_seconds) + "\n";
  }
  return s;
}

std::vector<std::string> results_csv_metric_columns(const std::string& text) {
  std::vector<std::string> cells = split_csv_line(text.substr(0, text.find('\n')));
  return cells.size() > 4 ? std::vector<std::string>(cells.begin() + 4, cells.end())
                          : std::vector<std::string>{};
}

std::vector<ResultsRow> parse_results_csv(const std::string& text, const std::string& name) {
  return parse_rows<ResultsRow>(text, name, "scenario,trial,seed,outcome", 4,
                                [](const std::vector<std::string>& c) {
                                  ResultsRow r;
                                  r.scenario = c[0];
                                  r.trial = std::stoi(c[1]);
                                  r.seed = std::stoull(c[2]);
                                  r.outcome = c[3];
                                  return r;
                                });
}

std::vector<std::pair<std::pair<std::string, std::uint64_t>, std::optional<double>>>
parse_timing_csv(const std::string& text, const std::string& name) {
  using Row = std::pair<std::pair<std::string, std::uint64_t>, std::optional<double>>;
  return parse_rows<Row>(text, name, "scenario,seed,wall_seconds", 2,
                         [](const std::vector<std::string>& c) {
                           Row r{{c[0], std::stoull(c[1])}, std::nullopt};
                           if (c.size() > 2 && !c[2].empty()) r.second = parse_double(c[2]);
                           return r;
                         });
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path + ": cannot write");
}

}  // namespace teleop::app
