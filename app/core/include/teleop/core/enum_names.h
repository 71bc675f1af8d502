#pragma once
/// \file Names of enum values declared once, as a table: to_string and the parse both iterate it
/// (log columns, scenario keys and event names are written and read from the same strings).
#include <cstddef>
#include <optional>
#include <string_view>

namespace teleop {

/// One row of an enum's name table.
template <typename E>
struct EnumName {
  E value;
  const char* name;
};

/// The name of `value` in `table`, or "?" when the table lacks it.
template <typename E, std::size_t N>
constexpr const char* name_of(const EnumName<E> (&table)[N], E value) noexcept {
  for (const EnumName<E>& row : table) {
    if (row.value == value) return row.name;
  }
  return "?";
}

/// The value named `name` in `table`, or nothing.
template <typename E, std::size_t N>
constexpr std::optional<E> value_of(const EnumName<E> (&table)[N], std::string_view name) noexcept {
  for (const EnumName<E>& row : table) {
    if (name == row.name) return row.value;
  }
  return std::nullopt;
}

}  // namespace teleop
