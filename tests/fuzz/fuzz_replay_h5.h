#pragma once
// The fuzz_replay_h5 generator and property (also run by FuzzRegressions.ReplayH5): the replay
// device's HDF5 episode reader (read_stylus_h5). The fuzz input is not the file's bytes: it drives
// a small generator that writes a structurally valid HDF5 file whose /raw/ datasets have fuzzed
// presence, type (dataset or group), element type, rank, shape and values. Fuzzing libhdf5's own
// file-format parser with raw bytes would mostly report bugs in Debian's libhdf5, not in our
// reader; what we own is the validation of what a file holds. Property: the reader returns finite,
// strictly increasing, unit-quaternion rows, or throws ConfigError. Anything else (another
// exception, a crash, a sanitizer report) is a finding.
#include <hdf5.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "teleop/core/param.h"
#include "teleop/recording/h5.h"
#include "teleop/replay/replay_device.h"

namespace teleop::fuzz {

/// Reads the fuzz input front to back; zeros once it is exhausted.
class Bytes {
 public:
  Bytes(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {}
  std::uint8_t u8() { return i_ < n_ ? d_[i_++] : 0; }
  double f64() {
    std::uint64_t bits = 0;
    for (int k = 0; k < 8; ++k) bits = (bits << 8) | u8();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }

 private:
  const std::uint8_t* d_;
  std::size_t n_, i_ = 0;
};

/// One /raw/ dataset as the generator writes it.
inline void write_dataset(hid_t group, const char* name, std::size_t want_cols, Bytes& in) {
  const std::uint8_t mode = in.u8();
  if (mode % 8 == 0) return;  // absent
  if (mode % 8 == 1) {        // a group where a dataset is expected
    H5Gclose(H5Gcreate2(group, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    return;
  }
  const hsize_t rows = in.u8() % 24;
  // Mostly the expected column count, sometimes another one or a 1-D / 3-D shape.
  const std::uint8_t shape = in.u8();
  hsize_t cols = shape % 4 == 0 ? shape % 6 : want_cols;
  const int rank = shape % 7 == 0 ? 3 : (cols == 1 && shape % 2 ? 1 : 2);
  const hsize_t dims[3] = {rows, cols, 2};
  const hid_t types[] = {H5T_NATIVE_DOUBLE, H5T_NATIVE_FLOAT, H5T_NATIVE_INT32, H5T_NATIVE_UINT8};
  const hid_t type = types[in.u8() % 4];
  const hid_t space = H5Screate_simple(rank, dims, nullptr);
  const hid_t ds = H5Dcreate2(group, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  std::size_t n = static_cast<std::size_t>(rows) * (rank == 1 ? 1 : cols) * (rank == 3 ? 2 : 1);
  std::vector<double> v(n);
  // Values: well-formed (increasing times, unit quaternions, small positions) or raw bits.
  const bool raw = in.u8() % 3 == 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (raw) {
      v[i] = in.f64();
    } else if (std::strcmp(name, "t") == 0) {
      v[i] = 0.001 * static_cast<double>(i + 1) * (in.u8() % 16 == 0 ? -1.0 : 1.0);
    } else if (std::strcmp(name, "stylus_q") == 0) {
      v[i] = (i % 4 == 3) ? 1.0 : 0.0;
    } else {
      v[i] = static_cast<double>(static_cast<std::int8_t>(in.u8())) * 0.001;
    }
  }
  if (n > 0) H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(ds);
  H5Sclose(space);
}

inline std::string check_replay_h5_file(const std::string& path) {
  try {
    double last_t = -INFINITY;
    for (const auto& r : teleop::replay::read_stylus_h5(path)) {
      if (!std::isfinite(r.t) || !(r.t > last_t)) return "times not finite and increasing";
      if (!r.pose.p.allFinite()) return "non-finite position";
      if (std::abs(r.pose.q.norm() - 1.0) > 1e-9) return "non-unit quaternion";
      last_t = r.t;
    }
  } catch (const teleop::ConfigError&) {
  } catch (const std::exception& e) {
    return std::string("not a ConfigError: ") + e.what();
  }
  return "";
}

/// Writes the HDF5 file the fuzz input `data` describes to `path` and checks the reader on it.
/// Returns "" when the property holds, else what failed.
inline std::string check_replay_h5_input(const std::uint8_t* data, std::size_t size,
                                         const std::string& path) {
  h5::quiet_errors();
  Bytes in(data, size);
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) return "cannot create " + path;
  if (in.u8() % 16 != 0) {  // sometimes no /raw group at all
    const hid_t raw = H5Gcreate2(f, "raw", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    write_dataset(raw, "t", 1, in);
    write_dataset(raw, "stylus", 3, in);
    write_dataset(raw, "stylus_q", 4, in);
    write_dataset(raw, "engaged", 1, in);
    write_dataset(raw, "events", 1, in);
    H5Gclose(raw);
  }
  H5Fclose(f);
  std::string why = check_replay_h5_file(path);
  std::remove(path.c_str());
  return why;
}

}  // namespace teleop::fuzz
