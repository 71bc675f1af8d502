// The session's event log: fixed capacity (the rest counted), texts kept once and truncated.
#include "teleop/engine/event_log.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "alloc_guard.h"

namespace teleop {
namespace {

TEST(EventLog, RecordsAtTheCurrentTickAndCountsWhatDoesNotFit) {
  auto log = std::make_unique<EventLog>();
  log->set_tick(7);
  log->record(1u << 17, 2.5, 3);
  ASSERT_EQ(log->count(), 1);
  EXPECT_EQ(log->at(0).tick, 7);
  EXPECT_EQ(log->at(0).kind, 1u << 17);
  EXPECT_EQ(log->at(0).value, 2.5);
  EXPECT_EQ(log->at(0).detail, 3);
  EXPECT_STREQ(log->text(0), "");
  for (int i = 1; i < EventLog::kMaxEvents + 5; ++i) log->record(1, 0.0);
  EXPECT_EQ(log->count(), EventLog::kMaxEvents);
  EXPECT_EQ(log->dropped(), 5);
}

TEST(EventLog, TextsAreTruncatedAndTheTableIsBounded) {
  auto log = std::make_unique<EventLog>();
  const std::string long_text(300, 'x');
  const std::uint8_t t = log->add_text(long_text.c_str());
  ASSERT_EQ(t, 1);
  log->record(1, 0.0, 0, t);
  EXPECT_EQ(std::string(log->text(0)), std::string(EventLog::kTextLength - 1, 'x'));
  for (int i = 1; i < EventLog::kMaxTexts; ++i) EXPECT_NE(log->add_text("e"), 0);
  EXPECT_EQ(log->add_text("one too many"), 0);
}

TEST(EventLog, RecordingNeverAllocates) {
  auto log = std::make_unique<EventLog>();
  test::AllocGuard guard;
  for (int i = 0; i < 100; ++i) log->record(1, i);
  log->add_text("device error");
  EXPECT_EQ(guard.count(), 0u);
}

}  // namespace
}  // namespace teleop
