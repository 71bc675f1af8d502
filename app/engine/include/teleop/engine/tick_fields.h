#pragma once
/// \file The field table of TickRecord: every member declared once with its type, component
/// count, unit, frame and description, and where it is written (log.csv columns, the HDF5
/// episode's `/raw/` datasets). The run writer, the episode recorder and reader, the episode CSV
/// export and the docs table (docs/recording.md, checked by `TickFields.DocsTable`) iterate it.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "teleop/engine/tick_record.h"

namespace teleop {

/// Element type of a tick field (all components of a field share it).
enum class FieldType : std::uint8_t { kF64, kI64, kU8, kU32 };

/// Bytes of one element of `t`.
constexpr std::size_t field_type_size(FieldType t) noexcept {
  return t == FieldType::kF64 || t == FieldType::kI64 ? 8 : t == FieldType::kU32 ? 4 : 1;
}

/// "float64", "int64", "uint8", "uint32" (the HDF5 / numpy dtype name).
const char* to_string(FieldType t) noexcept;

/// Which outputs carry a field (bits of TickField::outputs).
enum TickOutput : std::uint8_t {
  kInLog = 1u << 0,           ///< a log.csv column on every run
  kInLogPassivity = 1u << 1,  ///< a log.csv column while passivity.mode != off
  kInLogTank = 1u << 2,       ///< a log.csv column while the feedback's energy tank is on
  kInRaw = 1u << 3,           ///< a `/raw/<name>` dataset of the HDF5 episode
};

/// One member of TickRecord.
struct TickField {
  const char* name;        ///< member name = `/raw/` dataset name
  FieldType type;          ///< element type
  std::size_t offset;      ///< offsetof(TickRecord, member)
  std::uint8_t count;      ///< components (1 for a scalar)
  const char* components;  ///< component names, ", "-separated ("x, y, z"); "" for a scalar
  const char* unit;        ///< SI unit ("" when dimensionless)
  const char* frame;       ///< coordinate frame ("" when none)
  const char* description;
  std::uint8_t outputs;  ///< TickOutput bits
  const char* log_name;  ///< log.csv column of a scalar when not `name` (e.g. "E_in"), else ""

  /// Bytes the member occupies (count x element size).
  constexpr std::size_t size() const noexcept { return count * field_type_size(type); }
  /// True when `output` (a TickOutput bit) carries this field.
  constexpr bool in(std::uint8_t output) const noexcept { return (outputs & output) != 0; }
};

/// Every member of TickRecord, in declaration (offset) order.
std::span<const TickField> tick_fields() noexcept;

/// The field named `name`, or nullptr.
const TickField* find_tick_field(const std::string& name) noexcept;

/// Component `c` of field `f` of `r`, converted to double.
double tick_value(const TickRecord& r, const TickField& f, std::size_t c) noexcept;

/// Sets component `c` of field `f` of `r` from a double (integers truncated toward zero).
void set_tick_value(TickRecord& r, const TickField& f, std::size_t c, double x) noexcept;

/// The address of field `f` in `r` (count x element bytes, contiguous).
inline const void* tick_field_data(const TickRecord& r, const TickField& f) noexcept {
  return reinterpret_cast<const unsigned char*>(&r) + f.offset;
}

/// The names of the components of `f` ({"x", "y", "z"}); empty for a scalar.
std::vector<std::string> component_names(const TickField& f);

/// log.csv column names of `f`: `name_x`, ... per component, or the (log) name of a scalar.
std::vector<std::string> log_column_names(const TickField& f);

/// The Markdown table of docs/recording.md ("Per-tick fields"): one row per field.
std::string tick_fields_markdown();

}  // namespace teleop
