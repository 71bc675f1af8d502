#include "teleop/recording/h5.h"

#include <algorithm>
#include <charconv>
#include <filesystem>

namespace teleop::h5 {

void Id::reset() noexcept {
  if (id_ >= 0) H5Idec_ref(id_);
  id_ = -1;
}

void quiet_errors() noexcept { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

Id open_read(const std::string& path) {
  quiet_errors();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw ConfigError(path + ": cannot open the episode: no such file");
  }
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    throw ConfigError(path + ": cannot open the episode: not an HDF5 file");
  }
  Id f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!f) throw ConfigError(path + ": cannot open the episode: truncated or corrupt HDF5 file");
  return f;
}

bool has_dataset(hid_t file, const std::string& name) {
  // Check each path component: H5Lexists fails (not false) when a parent is missing.
  size_t pos = 0;
  while ((pos = name.find('/', pos + 1)) != std::string::npos) {
    if (H5Lexists(file, name.substr(0, pos).c_str(), H5P_DEFAULT) <= 0) return false;
  }
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0) return false;
  H5O_info_t info;
  if (H5Oget_info_by_name(file, name.c_str(), &info, H5P_DEFAULT) < 0) return false;
  return info.type == H5O_TYPE_DATASET;
}

void require_rows(const Table& table, const std::string& path, const std::string& name, size_t rows,
                  const std::string& reference) {
  if (table.rows == rows) return;
  throw ConfigError(path + ": dataset '" + name + "' has " + std::to_string(table.rows) +
                    " rows, '" + reference + "' has " + std::to_string(rows));
}

Table read_table(hid_t file, const std::string& path, const std::string& name, size_t cols) {
  const std::string where = path + ": dataset '" + name + "'";
  if (!has_dataset(file, name)) throw ConfigError(where + " is missing");
  Id d(H5Dopen2(file, name.c_str(), H5P_DEFAULT));
  if (!d) throw ConfigError(where + ": cannot open (corrupt file?)");
  Id type(H5Dget_type(d.get()));
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER && cls != H5T_ENUM) {
    throw ConfigError(where + ": expected numbers");
  }
  Id space(H5Dget_space(d.get()));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  hsize_t dims[2] = {0, 1};
  if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0) {
    throw ConfigError(where + ": expected a 1-D or 2-D dataset, got rank " + std::to_string(rank));
  }
  Table t;
  t.rows = dims[0];
  t.cols = rank == 2 ? dims[1] : 1;
  if (cols != 0 && t.cols != cols) {
    throw ConfigError(where + ": expected shape (N, " + std::to_string(cols) + "), got (" +
                      std::to_string(t.rows) + ", " + std::to_string(t.cols) + ")");
  }
  t.data.resize(t.rows * t.cols);
  if (t.rows > 0 &&
      H5Dread(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, t.data.data()) < 0) {
    throw ConfigError(where + ": cannot read the data (truncated or corrupt file?)");
  }
  return t;
}

std::vector<std::string> list_group(hid_t file, const std::string& group) {
  std::vector<std::string> names;
  if (H5Lexists(file, group.c_str(), H5P_DEFAULT) <= 0) return names;
  Id g(H5Gopen2(file, group.c_str(), H5P_DEFAULT));
  if (!g) return names;
  H5G_info_t info;
  if (H5Gget_info(g.get(), &info) < 0) return names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t n =
        H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (n < 0) continue;
    std::string s(static_cast<size_t>(n) + 1, '\0');
    H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, s.data(), s.size(),
                       H5P_DEFAULT);
    s.resize(static_cast<size_t>(n));
    names.push_back(s);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string root_attribute_text(hid_t file, const std::string& name) {
  if (H5Aexists(file, name.c_str()) <= 0) return "";
  Id a(H5Aopen(file, name.c_str(), H5P_DEFAULT));
  Id type(H5Aget_type(a.get()));
  if (H5Tget_class(type.get()) == H5T_STRING) {
    if (H5Tis_variable_str(type.get()) > 0) {
      char* s = nullptr;
      Id mem(H5Tcopy(H5T_C_S1));
      H5Tset_size(mem.get(), H5T_VARIABLE);
      H5Tset_cset(mem.get(), H5Tget_cset(type.get()));
      if (H5Aread(a.get(), mem.get(), &s) < 0 || s == nullptr) return "";
      std::string out(s);
      H5free_memory(s);
      return out;
    }
    std::string s(H5Tget_size(type.get()), '\0');
    if (H5Aread(a.get(), type.get(), s.data()) < 0) return "";
    return s.substr(0, s.find('\0'));
  }
  double v = 0.0;
  if (H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v) < 0) return "";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace teleop::h5
