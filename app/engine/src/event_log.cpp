#include "teleop/engine/event_log.h"

#include <cstring>

namespace teleop {

void EventLog::record(std::uint32_t kind, double value, std::uint8_t detail,
                      std::uint8_t text) noexcept {
  if (count_ >= kMaxEvents) {
    ++dropped_;
    return;
  }
  events_[static_cast<size_t>(count_++)] = {tick_, kind, value, detail, text};
}

std::uint8_t EventLog::add_text(const char* text) noexcept {
  if (text_count_ >= kMaxTexts) return 0;
  Text& t = texts_[static_cast<size_t>(text_count_)];
  t.fill('\0');
  std::strncpy(t.data(), text, t.size() - 1);
  return static_cast<std::uint8_t>(++text_count_);
}

const char* EventLog::text(int i) const noexcept {
  const int t = events_[static_cast<size_t>(i)].text;
  return t > 0 && t <= text_count_ ? texts_[static_cast<size_t>(t - 1)].data() : "";
}

}  // namespace teleop
