#include "csv_table.h"

#include <algorithm>
#include <charconv>
#include <fstream>

#include "report_error.h"

namespace teleop::report {
namespace {

const std::string kEmpty;

/// Splits one CSV line into fields; false if a quote is left open.
bool split_fields(const std::string& line, std::vector<std::string>& fields) {
  fields.clear();
  std::string field;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(std::move(field));
      field.clear();
    } else {
      field += c;
    }
  }
  fields.push_back(std::move(field));
  return !quoted;
}

}  // namespace

std::optional<double> parse_number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (*begin == '+') ++begin;
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

CsvTable CsvTable::read(const std::string& path, const std::vector<std::string>& keep_columns) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ReportError(path, 0, "cannot open");
  CsvTable table;
  table.path_ = path;
  std::string line;
  std::vector<std::string> fields;
  std::vector<int> kept;  // file column -> stored column, -1 = dropped
  int line_no = 0;
  size_t file_columns = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_no > 1 && line.empty()) continue;
    if (!split_fields(line, fields)) throw ReportError(path, line_no, "unterminated quote");
    if (line_no == 1) {
      if (line.empty()) throw ReportError(path, 1, "empty header line");
      file_columns = fields.size();
      for (const std::string& name : fields) {
        const bool keep =
            keep_columns.empty() ||
            std::find(keep_columns.begin(), keep_columns.end(), name) != keep_columns.end();
        if (keep &&
            std::find(table.columns_.begin(), table.columns_.end(), name) != table.columns_.end()) {
          throw ReportError(path, 1, "column '" + name + "' appears twice in the header");
        }
        kept.push_back(keep ? static_cast<int>(table.columns_.size()) : -1);
        if (keep) table.columns_.push_back(name);
      }
      continue;
    }
    if (fields.size() != file_columns) {
      throw ReportError(path, line_no,
                        std::to_string(fields.size()) + " cells, but the header has " +
                            std::to_string(file_columns) + " columns");
    }
    std::vector<std::string> row(table.columns_.size());
    for (size_t i = 0; i < fields.size(); ++i) {
      if (kept[i] >= 0) row[static_cast<size_t>(kept[i])] = std::move(fields[i]);
    }
    table.cells_.push_back(std::move(row));
    table.lines_.push_back(line_no);
  }
  if (in.bad()) throw ReportError(path, line_no, "read error");
  if (line_no == 0) throw ReportError(path, 0, "empty file (no header)");
  return table;
}

std::optional<size_t> CsvTable::index_of(const std::string& column) const {
  const auto it = std::find(columns_.begin(), columns_.end(), column);
  if (it == columns_.end()) return std::nullopt;
  return static_cast<size_t>(it - columns_.begin());
}

const std::string& CsvTable::text(size_t row, const std::string& column) const {
  const auto i = index_of(column);
  return i ? cells_[row][*i] : kEmpty;
}

double CsvTable::number(size_t row, const std::string& column) const {
  const std::string& cell = text(row, column);
  if (cell.empty()) return kMissing;
  const auto value = parse_number(cell);
  if (!value) {
    throw ReportError(path_, lines_[row],
                      "column '" + column + "': '" + cell + "' is not a number");
  }
  return *value;
}

std::vector<double> CsvTable::numbers(const std::string& column) const {
  std::vector<double> out(cells_.size(), kMissing);
  if (!has(column)) return out;
  for (size_t r = 0; r < cells_.size(); ++r) out[r] = number(r, column);
  return out;
}

}  // namespace teleop::report
