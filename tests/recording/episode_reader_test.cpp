// The episode reader (GUI timeline) and the recorder's camera frames, Qt-free: an episode written
// with EpisodeRecorder / AsyncEpisodeRecorder from synthetic records with known values is read
// back with EpisodeReader, row for row.
#include "teleop/recording/episode_reader.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "error_text.h"
#include "teleop/core/param.h"
#include "teleop/recording/async_recorder.h"
#include "teleop/recording/episode_recorder.h"
#include "teleop/recording/h5.h"

namespace fs = std::filesystem;
using teleop::TickRecord;
using namespace teleop::recording;

namespace {

std::string tmp(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "teleop_episode_reader_test";
  fs::create_directories(dir);
  return (dir / name).string();
}

// Tick k of a synthetic run at 1 kHz: every field a known function of k.
TickRecord make(std::int64_t k, int joints = 6) {
  TickRecord r;
  r.tick = k;
  r.t = k / 1000.0;
  for (int c = 0; c < 3; ++c) {
    r.stylus[c] = 0.1 * c + k * 1e-5;
    r.p_h[c] = 0.2 + c + k * 1e-4;
    r.p_d[c] = 0.3 + c - k * 1e-4;
    r.p_c[c] = 0.4 + c + k * 2e-4;
    r.p_ee[c] = 0.5 + c + k * 3e-4;
    r.f_e[c] = -1.0 * c - k * 1e-3;
    r.f_ee[c] = 2.0 * c + k * 1e-3;
    r.f_h[c] = 3.0 * c - k * 2e-3;
    r.m_ee[c] = 0.01 * c + k * 1e-6;
    r.sat[c] = static_cast<std::uint8_t>((k / 100 + c) % 2);
  }
  r.joint_count = static_cast<std::uint8_t>(joints);
  for (int j = 0; j < joints; ++j) r.joints[j] = 0.1 * j + k * 1e-3;
  r.contact_state = static_cast<std::uint8_t>(k % 4);
  r.engaged = static_cast<std::uint8_t>(k > 10);
  r.events = static_cast<std::uint32_t>(k % 3 == 0 ? 1u << 17 : 0);
  const double a = k * 1e-3;  // a unit quaternion about z
  r.q_ee = {0, 0, std::sin(a / 2), std::cos(a / 2)};
  r.q_c = {0, std::sin(a / 4), 0, std::cos(a / 4)};
  r.stylus_q = {std::sin(a / 8), 0, 0, std::cos(a / 8)};
  return r;
}

EpisodeInfo info_with_camera(int w, int h) {
  EpisodeInfo info;
  info.scenario_name = "synthetic";
  info.scenario_yaml = "name: synthetic\n";
  info.cameras.push_back({"view", w, h, "test frames"});
  return info;
}

std::vector<std::uint8_t> frame_of(int w, int h, std::uint8_t v) {
  std::vector<std::uint8_t> f(static_cast<size_t>(w) * h * 3);
  for (size_t i = 0; i < f.size(); ++i) f[i] = static_cast<std::uint8_t>(v + i % 7);
  return f;
}

/// The ConfigError opening `path` as an episode says ("no error" when it opens).
std::string open_error(const std::string& path) {
  return teleop::test::error_text<teleop::ConfigError>([&] { EpisodeReader ep(path); }, "no error");
}

}  // namespace

TEST(EpisodeReader, ReadsBackEveryRawFieldAndTheActRowAtOrBefore) {
  const std::string path = tmp("plain.h5");
  {
    EpisodeInfo info;
    info.scenario_name = "synthetic";
    info.scenario_yaml = "name: synthetic\n";
    EpisodeRecorder rec(path, info);
    for (std::int64_t k = 0; k < 2500; ++k) rec.add(make(k));
    rec.finish("success");
  }
  const EpisodeReader ep(path);
  ASSERT_EQ(ep.size(), 2500u);
  EXPECT_EQ(ep.act_rows(), 125u);  // ceil(2500 / 20)
  EXPECT_TRUE(ep.complete());
  EXPECT_EQ(ep.rate_hz(), 1000);
  EXPECT_DOUBLE_EQ(ep.record_rate_hz(), 50.0);
  EXPECT_EQ(ep.scenario_name(), "synthetic");
  EXPECT_EQ(ep.scenario_yaml(), "name: synthetic\n");
  EXPECT_TRUE(ep.cameras().empty());
  for (std::int64_t k : {0, 1, 19, 20, 21, 777, 2499}) {
    const TickRecord want = make(k);
    const TickRecord got = ep.record(static_cast<size_t>(k));
    EXPECT_EQ(got.tick, k);
    EXPECT_DOUBLE_EQ(got.t, want.t);
    EXPECT_EQ(got.stylus, want.stylus);
    EXPECT_EQ(got.p_h, want.p_h);
    EXPECT_EQ(got.p_d, want.p_d);
    EXPECT_EQ(got.p_c, want.p_c);
    EXPECT_EQ(got.p_ee, want.p_ee);
    EXPECT_EQ(got.f_e, want.f_e);
    EXPECT_EQ(got.f_ee, want.f_ee);
    EXPECT_EQ(got.f_h, want.f_h);
    EXPECT_EQ(got.sat, want.sat);
    EXPECT_EQ(got.stylus_q, want.stylus_q);
    EXPECT_EQ(got.contact_state, want.contact_state);
    EXPECT_EQ(got.engaged, want.engaged);
    EXPECT_EQ(got.events, want.events);
    // Joints, orientations and torque come from the ACT row at or before tick k (every 20).
    const TickRecord row = make(k - k % 20);
    EXPECT_EQ(ep.act_row(static_cast<size_t>(k)), k / 20);
    EXPECT_EQ(got.joint_count, 6);
    EXPECT_EQ(got.joints, row.joints);
    EXPECT_EQ(got.q_ee, row.q_ee);
    EXPECT_EQ(got.q_c, row.q_c);
    EXPECT_EQ(got.m_ee, row.m_ee);
  }
  EXPECT_EQ(ep.index_at(-1.0), 0u);
  EXPECT_EQ(ep.index_at(0.0), 0u);
  EXPECT_EQ(ep.index_at(1.2345), 1234u);
  EXPECT_EQ(ep.index_at(1.234), 1234u);
  EXPECT_EQ(ep.index_at(99.0), 2499u);
}

TEST(EpisodeReader, RecordingStartedMidRunHasNoActRowBeforeTheFirstMultiple) {
  // The GUI can start recording at any tick: rows before the first multiple of the decimation
  // have no ACT row yet (no joints).
  const std::string path = tmp("midrun.h5");
  {
    EpisodeRecorder rec(path, EpisodeInfo{});
    for (std::int64_t k = 3455; k < 3600; ++k) rec.add(make(k));
    rec.finish("stopped");
  }
  const EpisodeReader ep(path);
  ASSERT_EQ(ep.size(), 145u);
  EXPECT_EQ(ep.record(0).tick, 3455);
  EXPECT_EQ(ep.act_row(0), -1);
  EXPECT_EQ(ep.record(0).joint_count, 0);
  EXPECT_EQ(ep.act_row(5), 0);  // tick 3460
  EXPECT_EQ(ep.record(5).joints, make(3460).joints);
  EXPECT_EQ(ep.act_rows(), 7u);  // 3460, 3480, ..., 3580
  EXPECT_EQ(ep.index_at(3.5), 45u);
}

TEST(EpisodeRecorder, CameraFramesOnePerActRowRepeatedWhenMissing) {
  const std::string path = tmp("camera.h5");
  const int w = 8, h = 6;
  long long frames = 0, repeated = 0;
  {
    EpisodeRecorder rec(path, info_with_camera(w, h));
    for (std::int64_t k = 0; k < 100; ++k) {
      rec.add(make(k));
      if (k % 20 != 0) continue;
      // Rows 0, 1, 3 get a frame; row 2 is missing (repeat); row 4's never comes (finish pads).
      if (k == 40) {
        rec.add_frame(0, nullptr, k);
      } else if (k != 80) {
        const auto f = frame_of(w, h, static_cast<std::uint8_t>(k));
        rec.add_frame(0, f.data(), k);
      }
    }
    rec.add_frame(0, frame_of(w, h, 1).data(), 99);  // not ignored: row 4 has no frame yet
    rec.add_frame(0, frame_of(w, h, 2).data(), 99);  // ignored: no ACT row left
    rec.finish("success");
    frames = rec.frames(0);
    repeated = rec.repeated_frames(0);
  }
  EXPECT_EQ(frames, 5);
  EXPECT_EQ(repeated, 1);
  const EpisodeReader ep(path);
  ASSERT_EQ(ep.cameras(), std::vector<std::string>{"view"});
  EXPECT_EQ(ep.camera_size("view"), (std::pair<int, int>{w, h}));
  EXPECT_EQ(ep.frame("view", 0), frame_of(w, h, 0));
  EXPECT_EQ(ep.frame("view", 1), frame_of(w, h, 20));
  EXPECT_EQ(ep.frame("view", 2), frame_of(w, h, 20));  // repeated
  EXPECT_EQ(ep.frame("view", 3), frame_of(w, h, 60));
  EXPECT_EQ(ep.frame("view", 4), frame_of(w, h, 1));
  EXPECT_THROW(ep.frame("view", 5), teleop::ConfigError);
  EXPECT_THROW(ep.frame("nope", 0), teleop::ConfigError);
  auto f = teleop::h5::open_read(path);
  const auto ticks = teleop::h5::read_table(f.get(), path, "/observations/image_ticks/view", 1);
  EXPECT_EQ(ticks.data, (std::vector<double>{0, 20, 20, 60, 99}));
}

TEST(AsyncEpisodeRecorder, WritesRecordsAndFramesInOrderOnItsThread) {
  const std::string path = tmp("async.h5");
  const int w = 4, h = 3;
  AsyncEpisodeRecorder rec(path, info_with_camera(w, h));
  for (std::int64_t k = 0; k < 1000; ++k) {
    rec.push(make(k, 3));
    if (k % 20 == 0) rec.push_frame(0, frame_of(w, h, static_cast<std::uint8_t>(k / 20)), k);
  }
  rec.finish("success");
  EXPECT_EQ(rec.ticks(), 1000);
  EXPECT_EQ(rec.act_rows(), 50);
  EXPECT_EQ(rec.frames(0), 50);
  EXPECT_EQ(rec.repeated_frames(0), 0);
  EXPECT_EQ(rec.dropped_frames(), 0);
  const EpisodeReader ep(path);
  EXPECT_EQ(ep.size(), 1000u);
  EXPECT_EQ(ep.record(999).p_ee, make(999).p_ee);
  EXPECT_EQ(ep.record(999).joint_count, 3);
  for (size_t i : {0u, 17u, 49u}) {
    EXPECT_EQ(ep.frame("view", i), frame_of(w, h, static_cast<std::uint8_t>(i)));
  }
}

TEST(EpisodeReader, BadFilesNameTheFileAndTheDataset) {
  const std::string bad = tmp("not_hdf5.h5");
  std::ofstream(bad) << "hello\n";
  const std::string not_hdf5 = open_error(bad);
  EXPECT_NE(not_hdf5.find("not_hdf5.h5: cannot open the episode: not an HDF5 file"),
            std::string::npos)
      << not_hdf5;
  // An HDF5 file without /raw/p_h (only /raw/t and /raw/tick).
  const std::string partial = tmp("partial.h5");
  {
    teleop::h5::Id f(H5Fcreate(partial.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    teleop::h5::Id g(H5Gcreate2(f.get(), "raw", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    const hsize_t n = 4;
    const double v[4] = {0, 0.001, 0.002, 0.003};
    for (const char* name : {"t", "tick"}) {
      teleop::h5::Id s(H5Screate_simple(1, &n, nullptr));
      teleop::h5::Id d(H5Dcreate2(g.get(), name, H5T_IEEE_F64LE, s.get(), H5P_DEFAULT, H5P_DEFAULT,
                                  H5P_DEFAULT));
      H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
    }
  }
  const std::string missing = open_error(partial);
  EXPECT_NE(missing.find("partial.h5: dataset '/raw/stylus' is missing"), std::string::npos)
      << missing;
}

TEST(EpisodeRecorder, KilledWithAFramePendingLeavesEqualLengths) {
  // A child process records (flushing on every record) and dies without finish() right after an
  // ACT row whose frame has not arrived: the file holds images and ACT rows of equal length.
  const std::string path = tmp("killed_camera.h5");
  const int w = 4, h = 3;
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    EpisodeInfo info = info_with_camera(w, h);
    info.flush_interval_s = 0.0;
    auto* rec = new EpisodeRecorder(path, info);  // never destroyed: the process dies
    for (std::int64_t k = 0; k <= 60; ++k) {
      rec->add(make(k));
      if (k % 20 == 0 && k < 60) rec->add_frame(0, frame_of(w, h, 7).data(), k);
    }
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  const EpisodeReader ep(path);
  EXPECT_FALSE(ep.complete());
  EXPECT_EQ(ep.size(), 60u);     // ticks 0..59: the last flush was before tick 60's row
  EXPECT_EQ(ep.act_rows(), 3u);  // rows at 0, 20, 40
  EXPECT_EQ(ep.frame("view", 2), frame_of(w, h, 7));
  EXPECT_THROW(ep.frame("view", 3), teleop::ConfigError);
}
