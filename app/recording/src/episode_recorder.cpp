#include "teleop/recording/episode_recorder.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "teleop/engine/tick_fields.h"
#include "teleop/recording/h5.h"

namespace teleop::recording {

namespace {

constexpr hsize_t kChunkRows = 1000;
constexpr unsigned kDeflateLevel = 4;
// Camera frames: deflate level 1 (level 4 costs ~2x the CPU for a few % smaller frames).
constexpr unsigned kImageDeflateLevel = 1;

void set_string_attr(hid_t obj, const char* name, const std::string& value) {
  h5::Id type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  h5::Id space(H5Screate(H5S_SCALAR));
  if (H5Aexists(obj, name) > 0) H5Adelete(obj, name);
  h5::Id a(H5Acreate2(obj, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
  const char* p = value.c_str();
  if (!a || H5Awrite(a.get(), type.get(), &p) < 0) {
    throw std::runtime_error(std::string("cannot write the attribute '") + name + "'");
  }
}

template <typename T>
void set_number_attr(hid_t obj, const char* name, hid_t file_type, hid_t mem_type, T value) {
  h5::Id space(H5Screate(H5S_SCALAR));
  if (H5Aexists(obj, name) > 0) H5Adelete(obj, name);
  h5::Id a(H5Acreate2(obj, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!a || H5Awrite(a.get(), mem_type, &value) < 0) {
    throw std::runtime_error(std::string("cannot write the attribute '") + name + "'");
  }
}

// numpy/h5py's boolean: an int8 enum {FALSE = 0, TRUE = 1} (what ACT's `attrs['sim'] = True`
// writes).
void set_bool_attr(hid_t obj, const char* name, bool value) {
  h5::Id type(H5Tenum_create(H5T_NATIVE_INT8));
  signed char f = 0, t = 1;
  H5Tenum_insert(type.get(), "FALSE", &f);
  H5Tenum_insert(type.get(), "TRUE", &t);
  const signed char v = value ? 1 : 0;
  set_number_attr(obj, name, type.get(), type.get(), v);
}

// One extendible dataset and its buffer of not-yet-written rows.
struct Column {
  h5::Id dset;
  hid_t mem_type = -1;
  size_t cols = 1;
  size_t elem = 8;
  int rank = 1;
  std::vector<unsigned char> buf;
  hsize_t buffered = 0;
  hsize_t written = 0;

  template <typename T>
  void put(const T* v) noexcept {
    std::memcpy(buf.data() + buffered * cols * elem, v, cols * elem);
    ++buffered;
  }
  // Appends the buffered rows to the file. Returns false on an HDF5 error.
  bool write() noexcept {
    if (buffered == 0) return true;
    const hsize_t dims[2] = {written + buffered, cols};
    if (H5Dset_extent(dset.get(), dims) < 0) return false;
    h5::Id fspace(H5Dget_space(dset.get()));
    const hsize_t start[2] = {written, 0};
    const hsize_t count[2] = {buffered, cols};
    if (H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0) {
      return false;
    }
    h5::Id mspace(H5Screate_simple(rank, count, nullptr));
    if (H5Dwrite(dset.get(), mem_type, mspace.get(), fspace.get(), H5P_DEFAULT, buf.data()) < 0) {
      return false;
    }
    written += buffered;
    buffered = 0;
    return true;
  }
};

struct Attr {
  const char* key;
  std::string value;
};

// One camera: /observations/images/<name> (N x H x W x 3 uint8, one frame per chunk) and the tick
// each frame shows, /observations/image_ticks/<name>.
struct Camera {
  h5::Id dset;
  hsize_t h = 0, w = 0;
  std::vector<std::uint8_t> last;  // the previous frame (repeated when a frame is missing)
  long long written = 0;
  long long repeated = 0;
  Column ticks;
  std::int64_t last_tick = -1;

  bool write(const std::uint8_t* rgb) noexcept {
    const hsize_t dims[4] = {static_cast<hsize_t>(written) + 1, h, w, 3};
    if (H5Dset_extent(dset.get(), dims) < 0) return false;
    h5::Id fspace(H5Dget_space(dset.get()));
    const hsize_t start[4] = {static_cast<hsize_t>(written), 0, 0, 0};
    const hsize_t count[4] = {1, h, w, 3};
    if (H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0) {
      return false;
    }
    h5::Id mspace(H5Screate_simple(4, count, nullptr));
    if (H5Dwrite(dset.get(), H5T_NATIVE_UINT8, mspace.get(), fspace.get(), H5P_DEFAULT, rgb) < 0) {
      return false;
    }
    ++written;
    return true;
  }
};

}  // namespace

struct EpisodeRecorder::Impl {
  h5::Id file, raw_group, obs;
  bool deflate = false;
  // /raw/: one dataset per TickRecord field marked kInRaw (tick_fields.h)
  std::vector<std::pair<const TickField*, Column>> raw;
  // ACT
  bool act_ready = false;
  bool qpos_is_joints = true;
  size_t dof = 0;
  Column act_t, qpos, qvel, effort, ee_pose, ft_wrench, action;
  std::array<double, 7> prev_q{};
  bool have_prev = false;
  std::vector<Camera> cameras;

  std::vector<Column*> columns() {
    std::vector<Column*> v = {&act_t, &qpos, &qvel, &effort, &ee_pose, &ft_wrench, &action};
    for (auto& [field, c] : raw) v.push_back(&c);
    for (Camera& c : cameras) v.push_back(&c.ticks);
    return v;
  }

  void make_cameras(const std::vector<CameraInfo>& infos) {
    if (infos.empty()) return;
    h5::Id images(H5Gcreate2(obs.get(), "images", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    h5::Id ticks(H5Gcreate2(obs.get(), "image_ticks", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    if (!images || !ticks) throw std::runtime_error("cannot create the image groups");
    for (const CameraInfo& ci : infos) {
      if (ci.width <= 0 || ci.height <= 0 || ci.name.empty()) {
        throw std::runtime_error("camera '" + ci.name + "': bad name or size");
      }
      Camera c;
      c.h = static_cast<hsize_t>(ci.height);
      c.w = static_cast<hsize_t>(ci.width);
      c.last.assign(c.h * c.w * 3, 0);
      const hsize_t dims[4] = {0, c.h, c.w, 3}, maxdims[4] = {H5S_UNLIMITED, c.h, c.w, 3};
      const hsize_t chunk[4] = {1, c.h, c.w, 3};
      h5::Id space(H5Screate_simple(4, dims, maxdims));
      h5::Id dcpl(H5Pcreate(H5P_DATASET_CREATE));
      H5Pset_chunk(dcpl.get(), 4, chunk);
      if (deflate) H5Pset_deflate(dcpl.get(), kImageDeflateLevel);
      c.dset = h5::Id(H5Dcreate2(images.get(), ci.name.c_str(), H5T_STD_U8LE, space.get(),
                                 H5P_DEFAULT, dcpl.get(), H5P_DEFAULT));
      if (!c.dset) throw std::runtime_error("cannot create the dataset 'images/" + ci.name + "'");
      set_string_attr(c.dset.get(), "columns", "height, width, RGB");
      set_string_attr(c.dset.get(), "description", ci.description);
      set_string_attr(c.dset.get(), "alignment",
                      "frame i belongs to ACT row i (/observations/t[i]); "
                      "/observations/image_ticks/" +
                          ci.name + "[i] is the tick it shows (-1 for a black frame)");
      c.ticks = make(ticks.get(), ci.name.c_str(), 1, H5T_STD_I64LE, H5T_NATIVE_INT64,
                     {{"description", "tick shown by each frame of /observations/images/" +
                                          ci.name + " (the previous frame's tick when repeated)"}});
      cameras.push_back(std::move(c));
    }
  }

  Column make(hid_t group, const char* name, size_t cols, hid_t file_type, hid_t mem_type,
              const std::vector<Attr>& attrs) {
    Column c;
    c.cols = cols;
    c.rank = cols > 1 ? 2 : 1;
    c.mem_type = mem_type;
    c.elem = H5Tget_size(mem_type);
    c.buf.resize(kChunkRows * c.cols * c.elem);
    const hsize_t dims[2] = {0, cols}, maxdims[2] = {H5S_UNLIMITED, cols};
    const hsize_t chunk[2] = {kChunkRows, cols};
    h5::Id space(H5Screate_simple(c.rank, dims, maxdims));
    h5::Id dcpl(H5Pcreate(H5P_DATASET_CREATE));
    H5Pset_chunk(dcpl.get(), c.rank, chunk);
    if (deflate) {
      H5Pset_shuffle(dcpl.get());  // byte shuffle: smaller and faster to deflate for doubles
      H5Pset_deflate(dcpl.get(), kDeflateLevel);
    }
    c.dset = h5::Id(
        H5Dcreate2(group, name, file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT));
    if (!c.dset) throw std::runtime_error(std::string("cannot create the dataset '") + name + "'");
    for (const Attr& a : attrs) set_string_attr(c.dset.get(), a.key, a.value);
    return c;
  }

  // The /raw/ dataset of `f`, with its units, frame, columns and description attributes.
  void make_raw(const TickField& f) {
    static const hid_t file_types[] = {H5T_IEEE_F64LE, H5T_STD_I64LE, H5T_STD_U8LE, H5T_STD_U32LE};
    static const hid_t mem_types[] = {H5T_NATIVE_DOUBLE, H5T_NATIVE_INT64, H5T_NATIVE_UINT8,
                                      H5T_NATIVE_UINT32};
    const auto type = static_cast<size_t>(f.type);
    std::vector<Attr> attrs;
    for (const Attr& a : {Attr{"units", f.unit}, Attr{"frame", f.frame},
                          Attr{"columns", f.components}, Attr{"description", f.description}}) {
      if (!a.value.empty()) attrs.push_back(a);
    }
    raw.emplace_back(
        &f, make(raw_group.get(), f.name, f.count, file_types[type], mem_types[type], attrs));
  }

  void make_act(const TickRecord& r) {
    qpos_is_joints = r.joint_count > 0;
    dof = qpos_is_joints ? r.joint_count : 3;
    const hid_t d = H5T_IEEE_F64LE, m = H5T_NATIVE_DOUBLE;
    const std::string qsrc = qpos_is_joints
                                 ? "measured joint positions (TickRecord::joints)"
                                 : "the remote has no joints (Cartesian point robot): p_ee x, y, z";
    act_t = make(obs.get(), "t", 1, d, m, {{"units", "s"}, {"description", "time of each row"}});
    qpos = make(obs.get(), "qpos", dof, d, m,
                {{"units", qpos_is_joints ? "rad" : "m"}, {"description", qsrc}});
    qvel = make(obs.get(), "qvel", dof, d, m,
                {{"units", qpos_is_joints ? "rad/s" : "m/s"},
                 {"description",
                  "backward difference of qpos at the record rate: (qpos[i] - "
                  "qpos[i-1]) * record_rate_hz; row 0 is zero"}});
    effort = make(obs.get(), "effort", dof, d, m,
                  {{"units", "N m"},
                   {"description", "joint efforts: not available from the remote plugins, zeros"}});
    set_bool_attr(effort.dset.get(), "available", false);
    ee_pose = make(obs.get(), "ee_pose", 7, d, m,
                   {{"units", "m, unit quaternion"},
                    {"frame", "robot base R_b"},
                    {"columns", "x, y, z, qx, qy, qz, qw (measured end-effector pose)"}});
    ft_wrench = make(obs.get(), "ft_wrench", 6, d, m,
                     {{"units", "N, N m"},
                      {"frame", "end-effector / sensor frame R_e"},
                      {"columns",
                       "fx, fy, fz (gravity-compensated contact force f_ee), "
                       "tx, ty, tz (raw wrist torque)"}});
    action = make(file.get(), "action", 7, d, m,
                  {{"units", "m, unit quaternion"},
                   {"frame", "robot base R_b"},
                   {"columns", "x, y, z, qx, qy, qz, qw (commanded compliant pose p_c, q_c)"}});
    act_ready = true;
  }
};

int decimation(int rate_hz, double record_rate_hz) {
  const double n = rate_hz / record_rate_hz;
  if (!(record_rate_hz > 0) || record_rate_hz > rate_hz || std::abs(n - std::round(n)) > 1e-9) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "--record-rate %g: expected a rate that divides the control rate %d Hz "
                  "(e.g. 50, 100, %d)",
                  record_rate_hz, rate_hz, rate_hz);
    throw std::invalid_argument(buf);
  }
  return static_cast<int>(std::lround(n));
}

EpisodeRecorder::EpisodeRecorder(const std::string& path, const EpisodeInfo& info)
    : path_(path),
      impl_(std::make_unique<Impl>()),
      decimation_(decimation(info.rate_hz, info.record_rate_hz)),
      record_rate_hz_(info.record_rate_hz),
      flush_interval_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(info.flush_interval_s))) {
  h5::quiet_errors();
  Impl& m = *impl_;
  unsigned config = 0;
  m.deflate = H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0 &&
              H5Zget_filter_info(H5Z_FILTER_DEFLATE, &config) >= 0 &&
              (config & H5Z_FILTER_CONFIG_ENCODE_ENABLED) != 0;
  // No free-space reuse: a chunk rewritten after a flush never lands where the on-disk index of
  // the last flush still points, so a killed run keeps a readable file (docs/recording.md).
  h5::Id fcpl(H5Pcreate(H5P_FILE_CREATE));
  H5Pset_file_space_strategy(fcpl.get(), H5F_FSPACE_STRATEGY_NONE, 0, 1);
  m.file = h5::Id(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), H5P_DEFAULT));
  if (!m.file) throw std::runtime_error(path + ": cannot create the episode file");
  try {
    const hid_t root = m.file.get();
    set_bool_attr(root, "sim", info.sim);
    set_bool_attr(root, "complete", false);
    set_bool_attr(root, "compressed", m.deflate);
    set_string_attr(root, "scenario_name", info.scenario_name);
    set_string_attr(root, "scenario_yaml", info.scenario_yaml);
    set_string_attr(root, "console_version", info.console_version);
    set_string_attr(root, "layout",
                    "ALOHA/ACT episode + /raw/ full-rate streams (docs/recording.md)");
    set_number_attr(root, "seed", H5T_STD_U64LE, H5T_NATIVE_UINT64, info.seed);
    set_number_attr(root, "rate_hz", H5T_STD_I32LE, H5T_NATIVE_INT, info.rate_hz);
    set_number_attr(root, "record_rate_hz", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, info.record_rate_hz);
    std::string all;
    for (const auto& [section, plugin] : info.plugins) {
      set_string_attr(root, (section + "_plugin").c_str(), plugin);
      all += (all.empty() ? "" : "; ") + section + "=" + plugin;
    }
    set_string_attr(root, "plugins", all);
    for (const auto& [k, v] : info.attributes) set_string_attr(root, k.c_str(), v);

    m.raw_group = h5::Id(H5Gcreate2(root, "raw", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    m.obs = h5::Id(H5Gcreate2(root, "observations", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    if (!m.raw_group || !m.obs) throw std::runtime_error("cannot create the groups");
    for (const TickField& f : tick_fields()) {
      if (f.in(kInRaw)) m.make_raw(f);
    }
    m.make_cameras(info.cameras);
    if (H5Fflush(root, H5F_SCOPE_LOCAL) < 0) throw std::runtime_error("cannot flush");
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  last_flush_ = std::chrono::steady_clock::now();
}

EpisodeRecorder::~EpisodeRecorder() = default;

void EpisodeRecorder::add(const TickRecord& r) noexcept {
  Impl& m = *impl_;
  if (error_ != nullptr) return;
  auto full = [this](Column& c) {
    if (c.buffered == kChunkRows && !c.write()) error_ = "cannot append rows";
  };
  for (auto& [field, c] : m.raw) {
    c.put(static_cast<const unsigned char*>(tick_field_data(r, *field)));
    full(c);
  }
  ++raw_rows_;

  if (r.tick % decimation_ == 0) {
    if (!m.act_ready) {
      try {
        m.make_act(r);
      } catch (...) {
        error_ = "cannot create the ACT datasets";
        return;
      }
    }
    std::array<double, 7> q{};
    for (size_t j = 0; j < m.dof; ++j) q[j] = m.qpos_is_joints ? r.joints[j] : r.p_ee[j];
    std::array<double, 7> qd{}, zero{};
    if (m.have_prev) {
      for (size_t j = 0; j < m.dof; ++j) qd[j] = (q[j] - m.prev_q[j]) * record_rate_hz_;
    }
    m.prev_q = q;
    m.have_prev = true;
    const double ee[7] = {r.p_ee[0], r.p_ee[1], r.p_ee[2], r.q_ee[0],
                          r.q_ee[1], r.q_ee[2], r.q_ee[3]};
    const double ft[6] = {r.f_ee[0], r.f_ee[1], r.f_ee[2], r.m_ee[0], r.m_ee[1], r.m_ee[2]};
    const double act[7] = {r.p_c[0], r.p_c[1], r.p_c[2], r.q_c[0], r.q_c[1], r.q_c[2], r.q_c[3]};
    m.act_t.put(&r.t);
    m.qpos.put(q.data());
    m.qvel.put(qd.data());
    m.effort.put(zero.data());
    m.ee_pose.put(ee);
    m.ft_wrench.put(ft);
    m.action.put(act);
    for (Column* c : {&m.act_t, &m.qpos, &m.qvel, &m.effort, &m.ee_pose, &m.ft_wrench, &m.action}) {
      full(*c);
    }
    ++act_rows_;
  }
  maybe_flush();
}

void EpisodeRecorder::add_frame(size_t camera, const std::uint8_t* rgb,
                                std::int64_t source_tick) noexcept {
  Impl& m = *impl_;
  if (error_ != nullptr || camera >= m.cameras.size()) return;
  Camera& c = m.cameras[camera];
  if (c.written >= act_rows_) return;  // no ACT row for it (yet)
  if (rgb != nullptr) {
    std::memcpy(c.last.data(), rgb, c.last.size());
    c.last_tick = source_tick;
  } else {
    ++c.repeated;
  }
  if (!c.write(c.last.data())) {
    error_ = "cannot append a camera frame";
    return;
  }
  c.ticks.put(&c.last_tick);
  if (c.ticks.buffered == kChunkRows && !c.ticks.write()) error_ = "cannot append rows";
  maybe_flush();
}

long long EpisodeRecorder::frames(size_t camera) const noexcept {
  return impl_ && camera < impl_->cameras.size() ? impl_->cameras[camera].written : 0;
}

long long EpisodeRecorder::repeated_frames(size_t camera) const noexcept {
  return impl_ && camera < impl_->cameras.size() ? impl_->cameras[camera].repeated : 0;
}

void EpisodeRecorder::maybe_flush() noexcept {
  // With cameras, flush only once every camera has the frame of the last ACT row, so a killed
  // run leaves images and ACT datasets of equal length.
  for (const Camera& c : impl_->cameras) {
    if (c.written < act_rows_) return;
  }
  if (flushes_ == 0 && act_rows_ >= 1) {
    flush();  // the first ACT row: every dataset now exists on disk
    return;
  }
  if (std::chrono::steady_clock::now() - last_flush_ >= flush_interval_) flush();
}

void EpisodeRecorder::flush() noexcept {
  Impl& m = *impl_;
  for (Column* c : m.columns()) {
    if (c->dset && !c->write()) error_ = "cannot append rows";
  }
  if (H5Fflush(m.file.get(), H5F_SCOPE_LOCAL) < 0) error_ = "cannot flush the file";
  ++flushes_;
  last_flush_ = std::chrono::steady_clock::now();
}

void EpisodeRecorder::finish(const std::string& outcome) {
  if (!impl_->file) return;
  // A frame the GUI never delivered (the run stopped right after an ACT row) repeats the last.
  for (size_t i = 0; i < impl_->cameras.size(); ++i) {
    while (error_ == nullptr && impl_->cameras[i].written < act_rows_) add_frame(i, nullptr, -1);
  }
  flush();
  if (error_ == nullptr) {
    try {
      const hid_t root = impl_->file.get();
      for (Camera& c : impl_->cameras) {
        set_number_attr(c.dset.get(), "repeated_frames", H5T_STD_I64LE, H5T_NATIVE_INT64,
                        static_cast<std::int64_t>(c.repeated));
      }
      set_string_attr(root, "outcome", outcome);
      set_number_attr(root, "ticks", H5T_STD_I64LE, H5T_NATIVE_INT64,
                      static_cast<std::int64_t>(raw_rows_));
      set_bool_attr(root, "complete", true);
    } catch (const std::exception&) {
      error_ = "cannot write the final attributes";
    }
  }
  std::vector<Camera> counts;  // keep the frame counters readable after closing
  for (const Camera& c : impl_->cameras) {
    counts.emplace_back();
    counts.back().written = c.written;
    counts.back().repeated = c.repeated;
  }
  impl_ = std::make_unique<Impl>();  // closes every handle, then the file
  impl_->cameras = std::move(counts);
  if (error_ != nullptr) throw std::runtime_error(path_ + ": " + error_ + " (disk full?)");
}

}  // namespace teleop::recording
