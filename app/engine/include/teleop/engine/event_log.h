#pragma once
/// \file The session's audit log of events (safety, link, engagement, saturation, faults,
/// settings): a fixed-size buffer filled from the tick (noexcept, no allocation), with a small
/// table of texts (a device's own error text). The run writer turns it into events.jsonl.
#include <array>
#include <cstddef>
#include <cstdint>

namespace teleop {

/// One safety/session event (kept in a fixed-size buffer; the writer turns it into JSON).
struct SessionEventRecord {
  std::int64_t tick = 0;
  std::uint32_t kind = 0;  ///< one RemoteEvent, SessionEvent or LinkEvent bit
  double value = 0.0;      ///< e.g. the force that tripped a limit
  /// For safety kinds the SafetyCheck, for fault kinds the FaultKind; 0 otherwise.
  std::uint8_t detail = 0;
  /// 1 + the index of the event's text (EventLog::text), 0 when it has none.
  std::uint8_t text = 0;
};

/// Fixed-capacity event buffer; events past the capacity are counted, not kept.
class EventLog {
 public:
  static constexpr int kMaxEvents = 4096;  ///< events kept per run
  static constexpr int kMaxTexts = 32;     ///< distinct texts kept per run
  static constexpr int kTextLength = 160;  ///< bytes per text, terminator included

  /// The tick the next events are recorded at (the session sets it before each tick).
  void set_tick(std::int64_t tick) noexcept { tick_ = tick; }
  /// Appends one event at the current tick.
  void record(std::uint32_t kind, double value, std::uint8_t detail = 0,
              std::uint8_t text = 0) noexcept;
  /// Keeps `text` (truncated to kTextLength - 1 bytes) and returns its 1-based index for
  /// record(), or 0 once kMaxTexts texts are kept.
  std::uint8_t add_text(const char* text) noexcept;

  /// Events kept so far.
  int count() const noexcept { return count_; }
  /// Event `i` (0 <= i < count()).
  const SessionEventRecord& at(int i) const noexcept {
    return events_[static_cast<std::size_t>(i)];
  }
  /// Events not kept (buffer full).
  std::int64_t dropped() const noexcept { return dropped_; }
  /// The text of event `i` ("" when it has none).
  const char* text(int i) const noexcept;

 private:
  using Text = std::array<char, kTextLength>;
  std::array<SessionEventRecord, kMaxEvents> events_{};
  std::array<Text, kMaxTexts> texts_{};
  std::int64_t tick_ = 0;
  int count_ = 0;
  int text_count_ = 0;
  std::int64_t dropped_ = 0;
};

}  // namespace teleop
