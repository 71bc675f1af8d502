#pragma once
/// \file A small CSV reader for the batch files (results.csv, log.csv, trace.csv): columns by
/// header name, numbers parsed on demand, every error names the file and the line. Qt-free.
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace teleop::report {

/// Not-a-number: the value of an empty (missing) numeric cell.
inline constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

/// A CSV file read into memory: the header and the text of every cell, row by row.
class CsvTable {
 public:
  /// Reads `path`. The first line is the header; every later non-empty line must have as many
  /// cells as the header. Fields may be double-quoted ("" inside quotes is a quote). If
  /// `keep_columns` is not empty, only the named columns are stored (others are dropped while
  /// reading, which keeps large logs cheap); names listed but absent are simply missing.
  /// Throws ReportError ("path:line: ...") if the file cannot be read or is malformed.
  static CsvTable read(const std::string& path, const std::vector<std::string>& keep_columns = {});

  /// The file this table was read from.
  const std::string& path() const { return path_; }
  /// The stored column names, in file order.
  const std::vector<std::string>& columns() const { return columns_; }
  /// Whether a column of that name was stored.
  bool has(const std::string& column) const { return index_of(column).has_value(); }
  /// Number of data rows.
  size_t row_count() const { return cells_.size(); }
  /// The file line (1-based) that data row `row` came from.
  int line_of(size_t row) const { return lines_[row]; }
  /// The text of a cell ("" if the column is absent).
  const std::string& text(size_t row, const std::string& column) const;
  /// The number in a cell: kMissing if the cell is empty or the column absent. Throws
  /// ReportError naming the file, line and column if the cell is not a number.
  double number(size_t row, const std::string& column) const;
  /// A whole numeric column (kMissing where empty or absent), with the same errors as number().
  std::vector<double> numbers(const std::string& column) const;

 private:
  std::optional<size_t> index_of(const std::string& column) const;
  std::string path_;
  std::vector<std::string> columns_;
  std::vector<std::vector<std::string>> cells_;
  std::vector<int> lines_;
};

/// Parses `text` as a finite or infinite double (the whole string, no spaces); nullopt if it
/// is not a number.
std::optional<double> parse_number(const std::string& text);

}  // namespace teleop::report
