// The tick field table (tick_fields.h): it covers every member of TickRecord, keeps the
// log.csv column order of the golden logs, converts values both ways, and docs/recording.md
// holds its table.
#include "teleop/engine/tick_fields.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "teleop/engine/run_writer.h"

namespace teleop {
namespace {

TEST(TickFields, CoverEveryMemberOfTheRecord) {
  std::vector<const TickField*> by_offset;
  for (const TickField& f : tick_fields()) by_offset.push_back(&f);
  std::sort(by_offset.begin(), by_offset.end(),
            [](const TickField* a, const TickField* b) { return a->offset < b->offset; });
  // Between two fields only padding: less than the next field's element size.
  size_t end = 0;
  for (const TickField* f : by_offset) {
    EXPECT_GE(f->offset, end) << f->name << " overlaps the field before it";
    EXPECT_LT(f->offset - std::min(f->offset, end), field_type_size(f->type))
        << "a member before " << f->name << " is missing from the table";
    end = f->offset + f->size();
  }
  EXPECT_LT(sizeof(TickRecord) - end, alignof(TickRecord)) << "a last member is missing";
  EXPECT_EQ(find_tick_field("p_ee")->offset, offsetof(TickRecord, p_ee));
  EXPECT_EQ(find_tick_field("joints")->count, 7);
  EXPECT_EQ(find_tick_field("nope"), nullptr);
}

TEST(TickFields, LogColumnsInTheGoldenOrder) {
  const std::vector<std::string> base = {
      "t",     "stylus_x", "stylus_y", "stylus_z", "p_h_x",         "p_h_y",   "p_h_z",  "p_d_x",
      "p_d_y", "p_d_z",    "p_c_x",    "p_c_y",    "p_c_z",         "p_ee_x",  "p_ee_y", "p_ee_z",
      "f_e_x", "f_e_y",    "f_e_z",    "f_ee_x",   "f_ee_y",        "f_ee_z",  "f_h_x",  "f_h_y",
      "f_h_z", "sat_x",    "sat_y",    "sat_z",    "contact_state", "engaged", "events"};
  EXPECT_EQ(log_columns(), base);
  std::vector<std::string> all = base;
  for (const char* c :
       {"E_in", "E_out", "E_obs", "E_diss", "alpha", "E_obs_remote", "E_diss_remote", "tank_J"})
    all.emplace_back(c);
  EXPECT_EQ(log_columns(true, true), all);
  std::vector<std::string> tank = base;
  tank.emplace_back("tank_J");
  EXPECT_EQ(log_columns(false, true), tank);
}

TEST(TickFields, ValuesBothWays) {
  TickRecord r;
  r.tick = 123456789012LL;
  r.f_ee = {1.5, -2.25, 3.0};
  r.sat = {0, 1, 0};
  r.events = 0x80000001u;
  EXPECT_EQ(tick_value(r, *find_tick_field("tick"), 0), 123456789012.0);
  EXPECT_EQ(tick_value(r, *find_tick_field("f_ee"), 1), -2.25);
  EXPECT_EQ(tick_value(r, *find_tick_field("sat"), 1), 1.0);
  EXPECT_EQ(tick_value(r, *find_tick_field("events"), 0), 2147483649.0);
  TickRecord back;
  for (const TickField& f : tick_fields())
    for (size_t c = 0; c < f.count; ++c) set_tick_value(back, f, c, tick_value(r, f, c));
  EXPECT_EQ(std::memcmp(&back.tick, &r.tick, sizeof r.tick), 0);
  EXPECT_EQ(back.f_ee, r.f_ee);
  EXPECT_EQ(back.sat, r.sat);
  EXPECT_EQ(back.events, r.events);
  EXPECT_EQ(back.stylus_q, r.stylus_q);
  EXPECT_EQ(component_names(*find_tick_field("stylus_q")),
            (std::vector<std::string>{"qx", "qy", "qz", "qw"}));
  EXPECT_EQ(log_column_names(*find_tick_field("e_in")), std::vector<std::string>{"E_in"});
}

// docs/recording.md holds tick_fields_markdown() between its markers. To regenerate it:
// TELEOP_WRITE_DOCS=1 engine_tests --gtest_filter=TickFields.DocsTable
TEST(TickFields, DocsTable) {
  const std::string path = std::string(TELEOP_SOURCE_DIR) + "/docs/recording.md";
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << path;
  std::stringstream ss;
  ss << in.rdbuf();
  std::string doc = ss.str();
  const std::string begin = "<!-- BEGIN TICK FIELDS -->\n", end = "<!-- END TICK FIELDS -->";
  const size_t b = doc.find(begin), e = doc.find(end);
  ASSERT_NE(b, std::string::npos) << path << ": marker " << begin << " missing";
  ASSERT_NE(e, std::string::npos) << path << ": marker " << end << " missing";
  const std::string section = doc.substr(b + begin.size(), e - b - begin.size());
  const std::string expected = tick_fields_markdown();
  if (section != expected && std::getenv("TELEOP_WRITE_DOCS") != nullptr) {
    doc.replace(b + begin.size(), e - b - begin.size(), expected);
    std::ofstream(path, std::ios::binary) << doc;
    return;
  }
  EXPECT_EQ(section, expected) << path << " is out of date: run TELEOP_WRITE_DOCS=1 "
                               << "engine_tests --gtest_filter=TickFields.DocsTable";
}

}  // namespace
}  // namespace teleop
