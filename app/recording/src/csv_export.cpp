#include "teleop/recording/csv_export.h"

#include <charconv>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "teleop/recording/h5.h"

namespace teleop::h5 {

namespace {

std::string component(size_t cols, size_t c) {
  static const char* xyz[] = {"x", "y", "z"};
  static const char* quat[] = {"qx", "qy", "qz", "qw"};
  if (cols == 3) return xyz[c];
  if (cols == 4) return quat[c];
  return std::to_string(c);
}

}  // namespace

long long export_csv(const std::string& episode, const std::string& csv) {
  Id file = open_read(episode);
  const Table t = read_table(file.get(), episode, "/raw/t", 1);
  std::vector<std::string> names;
  std::vector<Table> tables;
  std::string header = "t";
  for (const std::string& n : list_group(file.get(), "/raw")) {
    if (n == "t") continue;
    const std::string path = "/raw/" + n;
    if (!has_dataset(file.get(), path)) continue;
    Table tab = read_table(file.get(), episode, path);
    require_rows(tab, episode, path, t.rows, "/raw/t");
    for (size_t c = 0; c < tab.cols; ++c) {
      header += ",raw/" + n + (tab.cols > 1 ? "/" + component(tab.cols, c) : "");
    }
    tables.push_back(std::move(tab));
  }
  std::FILE* f = std::fopen(csv.c_str(), "wb");
  if (!f) throw std::runtime_error(csv + ": cannot open for writing: " + std::strerror(errno));
  std::string buf = header + "\n";
  bool ok = true;
  char num[32];
  auto put = [&](double x) {
    const auto r = std::to_chars(num, num + sizeof num, x);
    buf.append(num, r.ptr);
  };
  for (size_t r = 0; r < t.rows; ++r) {
    put(t.at(r));
    for (const Table& tab : tables) {
      for (size_t c = 0; c < tab.cols; ++c) {
        buf += ',';
        put(tab.at(r, c));
      }
    }
    buf += '\n';
    if (buf.size() > (1u << 20)) {
      ok = ok && std::fwrite(buf.data(), 1, buf.size(), f) == buf.size();
      buf.clear();
    }
  }
  ok = ok && std::fwrite(buf.data(), 1, buf.size(), f) == buf.size();
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) throw std::runtime_error(csv + ": write failed (disk full?)");
  return static_cast<long long>(t.rows);
}

}  // namespace teleop::h5
