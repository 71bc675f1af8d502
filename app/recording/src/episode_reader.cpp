#include "teleop/recording/episode_reader.h"

#include <algorithm>
#include <cmath>

#include "teleop/engine/tick_fields.h"

namespace teleop::recording {

namespace {

// A boolean attribute (h5py's int8 enum); false when absent.
bool bool_attr(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return false;
  h5::Id a(H5Aopen(obj, name, H5P_DEFAULT));
  h5::Id type(H5Aget_type(a.get()));
  signed char v = 0;
  if (H5Tget_size(type.get()) != 1 || H5Aread(a.get(), type.get(), &v) < 0) return false;
  return v != 0;
}

}  // namespace

EpisodeReader::EpisodeReader(const std::string& path) : path_(path) {
  h5::quiet_errors();
  file_ = h5::open_read(path);
  const hid_t f = file_.get();
  const auto rate = h5::root_attribute_text(f, "rate_hz");
  if (!rate.empty()) rate_hz_ = static_cast<int>(std::lround(std::stod(rate)));
  const auto rec = h5::root_attribute_text(f, "record_rate_hz");
  if (!rec.empty()) record_rate_hz_ = std::stod(rec);
  scenario_yaml_ = h5::root_attribute_text(f, "scenario_yaml");
  scenario_name_ = h5::root_attribute_text(f, "scenario_name");
  complete_ = bool_attr(f, "complete");

  const h5::Table t = h5::read_table(f, path, "/raw/t", 1);
  raw_t_ = t.data;
  const size_t n = raw_t_.size();
  for (const TickField& field : tick_fields()) {
    if (!field.in(kInRaw)) continue;
    const std::string name = "/raw/" + std::string(field.name);
    h5::Table tab = name == "/raw/t" ? t : h5::read_table(f, path, name, field.count);
    h5::require_rows(tab, path, name, n, "/raw/t");
    if (name == "/raw/tick") {
      raw_tick_.resize(n);
      for (size_t i = 0; i < n; ++i) raw_tick_[i] = static_cast<std::int64_t>(tab.data[i]);
    }
    raw_.emplace_back(&field, std::move(tab));
  }

  // ACT rows (absent in an episode killed before its first row).
  if (h5::has_dataset(f, "/observations/t")) {
    const h5::Table at = h5::read_table(f, path, "/observations/t", 1);
    const size_t m = at.rows;
    auto act = [&](const char* name, size_t cols) {
      h5::Table tab = h5::read_table(f, path, name, cols);
      h5::require_rows(tab, path, name, m, "/observations/t");
      return tab;
    };
    qpos_ = act("/observations/qpos", 0);
    ee_pose_ = act("/observations/ee_pose", 7);
    action_ = act("/action", 7);
    ft_ = act("/observations/ft_wrench", 6);
    if (qpos_.cols > 7) {
      throw ConfigError(path + ": dataset '/observations/qpos': more than 7 joints");
    }
    act_tick_.resize(m);
    for (size_t i = 0; i < m; ++i) act_tick_[i] = std::llround(at.data[i] * rate_hz_);
    h5::Id q(H5Dopen2(f, "/observations/qpos", H5P_DEFAULT));
    qpos_is_joints_ = h5::root_attribute_text(q.get(), "units") == "rad";
  }
  for (const std::string& c : h5::list_group(f, "/observations/images")) {
    if (h5::has_dataset(f, "/observations/images/" + c)) cameras_.push_back(c);
  }
}

size_t EpisodeReader::index_at(double t) const {
  const auto it = std::upper_bound(raw_t_.begin(), raw_t_.end(), t);
  return it == raw_t_.begin() ? 0 : static_cast<size_t>(it - raw_t_.begin() - 1);
}

long long EpisodeReader::act_row(size_t i) const {
  const auto it = std::upper_bound(act_tick_.begin(), act_tick_.end(), raw_tick_[i]);
  return it == act_tick_.begin() ? -1 : static_cast<long long>(it - act_tick_.begin() - 1);
}

TickRecord EpisodeReader::record(size_t i) const {
  TickRecord r;
  for (const auto& [field, table] : raw_) {
    for (size_t c = 0; c < field->count; ++c) set_tick_value(r, *field, c, table.at(i, c));
  }
  const long long a = act_row(i);
  if (a >= 0) {
    const size_t k = static_cast<size_t>(a);
    if (qpos_is_joints_) {
      r.joint_count = static_cast<std::uint8_t>(qpos_.cols);
      for (size_t j = 0; j < qpos_.cols; ++j) r.joints[j] = qpos_.at(k, j);
    }
    for (size_t c = 0; c < 4; ++c) {
      r.q_ee[c] = ee_pose_.at(k, 3 + c);
      r.q_c[c] = action_.at(k, 3 + c);
    }
    for (size_t c = 0; c < 3; ++c) r.m_ee[c] = ft_.at(k, 3 + c);
  }
  return r;
}

std::pair<int, int> EpisodeReader::camera_size(const std::string& camera) const {
  const std::string name = "/observations/images/" + camera;
  if (!h5::has_dataset(file_.get(), name)) return {0, 0};
  h5::Id d(H5Dopen2(file_.get(), name.c_str(), H5P_DEFAULT));
  h5::Id space(H5Dget_space(d.get()));
  hsize_t dims[4] = {0, 0, 0, 0};
  if (H5Sget_simple_extent_ndims(space.get()) != 4) return {0, 0};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  return {static_cast<int>(dims[2]), static_cast<int>(dims[1])};
}

std::vector<std::uint8_t> EpisodeReader::frame(const std::string& camera, size_t row) const {
  const std::string name = "/observations/images/" + camera;
  const std::string where = path_ + ": dataset '" + name + "'";
  if (!h5::has_dataset(file_.get(), name)) throw ConfigError(where + " is missing");
  h5::Id d(H5Dopen2(file_.get(), name.c_str(), H5P_DEFAULT));
  h5::Id space(H5Dget_space(d.get()));
  hsize_t dims[4] = {0, 0, 0, 0};
  if (H5Sget_simple_extent_ndims(space.get()) != 4 ||
      H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0 || dims[3] != 3) {
    throw ConfigError(where + ": expected shape (N, H, W, 3)");
  }
  if (row >= dims[0]) {
    throw ConfigError(where + ": frame " + std::to_string(row) + " out of range (" +
                      std::to_string(dims[0]) + " frames)");
  }
  const hsize_t start[4] = {row, 0, 0, 0}, count[4] = {1, dims[1], dims[2], 3};
  H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
  h5::Id mspace(H5Screate_simple(4, count, nullptr));
  std::vector<std::uint8_t> out(dims[1] * dims[2] * 3);
  if (H5Dread(d.get(), H5T_NATIVE_UINT8, mspace.get(), space.get(), H5P_DEFAULT, out.data()) < 0) {
    throw ConfigError(where + ": cannot read frame " + std::to_string(row));
  }
  return out;
}

}  // namespace teleop::recording
