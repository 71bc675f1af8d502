#pragma once
/// \file Small RAII layer over the HDF5 C API and readers that turn every failure into a
/// ConfigError naming the file and the dataset. We use the C API rather than H5Cpp: it is what
/// the C++ API wraps, it exposes every property we need (file-space strategy, chunk cache,
/// filter availability) and it reports errors as return codes, which suits the recorder's
/// no-throw add().
#include <hdf5.h>

#include <string>
#include <vector>

#include "teleop/core/param.h"

namespace teleop::h5 {

/// Owns one HDF5 identifier (file, group, dataset, dataspace, type, property list, attribute).
class Id {
 public:
  Id() = default;
  /// Takes ownership of `id` (a negative id means "invalid").
  explicit Id(hid_t id) noexcept : id_(id) {}
  ~Id() { reset(); }
  Id(Id&& o) noexcept : id_(o.id_) { o.id_ = -1; }
  Id& operator=(Id&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      o.id_ = -1;
    }
    return *this;
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  /// The raw identifier (negative when invalid).
  hid_t get() const noexcept { return id_; }
  /// True when the identifier is valid.
  explicit operator bool() const noexcept { return id_ >= 0; }
  /// Closes the identifier (H5Idec_ref).
  void reset() noexcept;

 private:
  hid_t id_ = -1;
};

/// Silences HDF5's automatic error-stack printing on stderr (we report errors ourselves).
void quiet_errors() noexcept;

/// A 1-D or 2-D numeric dataset read into doubles (row-major).
struct Table {
  std::vector<double> data;
  size_t rows = 0;
  size_t cols = 1;  ///< 1 for a 1-D dataset
  double at(size_t r, size_t c = 0) const { return data[r * cols + c]; }
};

/// Opens `path` read-only. Throws ConfigError "<path>: cannot open: not an HDF5 file, or
/// truncated or corrupt" (or "no such file").
Id open_read(const std::string& path);
/// True when `name` (absolute, e.g. "/raw/stylus") exists in the file as a dataset.
bool has_dataset(hid_t file, const std::string& name);
/// Reads dataset `name` converted to double. `cols` = 0 accepts any column count, 1 requires a
/// 1-D dataset (or N x 1), n > 1 requires N x n. Throws ConfigError naming `path` and `name`.
Table read_table(hid_t file, const std::string& path, const std::string& name, size_t cols = 0);
/// Requires `table` (dataset `name` of `path`) to have `rows` rows, as dataset `reference` has.
/// Throws ConfigError "<path>: dataset '<name>' has R rows, '<reference>' has N".
void require_rows(const Table& table, const std::string& path, const std::string& name, size_t rows,
                  const std::string& reference);
/// Names of the members of group `group` (sorted by name); empty when it does not exist.
std::vector<std::string> list_group(hid_t file, const std::string& group);
/// A root attribute as text (strings as-is, numbers formatted); empty when absent.
std::string root_attribute_text(hid_t file, const std::string& name);

}  // namespace teleop::h5
