#include "teleop/recording/csv_export.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "teleop/engine/tick_fields.h"
#include "teleop/recording/h5.h"

namespace teleop::h5 {

long long export_csv(const std::string& episode, const std::string& csv) {
  Id file = open_read(episode);
  const Table t = read_table(file.get(), episode, "/raw/t", 1);
  // The /raw/ fields of the tick table (tick_fields.h) in name order, as the group lists them.
  std::vector<const TickField*> fields;
  for (const TickField& f : tick_fields()) {
    if (f.in(kInRaw) && std::strcmp(f.name, "t") != 0) fields.push_back(&f);
  }
  std::sort(fields.begin(), fields.end(), [](const TickField* a, const TickField* b) {
    return std::strcmp(a->name, b->name) < 0;
  });
  std::vector<Table> tables;
  std::string header = "t";
  for (const TickField* f : fields) {
    const std::string path = "/raw/" + std::string(f->name);
    Table tab = read_table(file.get(), episode, path, f->count);
    require_rows(tab, episode, path, t.rows, "/raw/t");
    if (f->count == 1) header += ",raw/" + std::string(f->name);
    for (const std::string& c : component_names(*f))
      header += ",raw/" + std::string(f->name) + "/" + c;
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
