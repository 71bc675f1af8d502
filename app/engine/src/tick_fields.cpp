#include "teleop/engine/tick_fields.h"

#include <array>
#include <cstring>
#include <type_traits>

namespace teleop {

namespace {

static_assert(std::is_standard_layout_v<TickRecord>, "offsetof needs a standard-layout record");

// Element type and component count of a member type: T or std::array<T, N>.
template <typename T>
constexpr FieldType element_type() {
  if constexpr (std::is_same_v<T, double>) return FieldType::kF64;
  if constexpr (std::is_same_v<T, std::int64_t>) return FieldType::kI64;
  if constexpr (std::is_same_v<T, std::uint8_t>) return FieldType::kU8;
  static_assert(std::is_same_v<T, double> || std::is_same_v<T, std::int64_t> ||
                    std::is_same_v<T, std::uint8_t> || std::is_same_v<T, std::uint32_t>,
                "a TickRecord member of a type the field table does not know");
  return FieldType::kU32;
}
template <typename T>
struct FieldShape {
  static constexpr FieldType type = element_type<T>();
  static constexpr std::uint8_t count = 1;
};
template <typename T, std::size_t N>
struct FieldShape<std::array<T, N>> {
  static constexpr FieldType type = element_type<T>();
  static constexpr std::uint8_t count = static_cast<std::uint8_t>(N);
};

// The type and count come from the member's declaration, so they cannot disagree with it.
#define TELEOP_TICK_FIELD(member, components, unit, frame, description, outputs, log_name)        \
  TickField {                                                                                     \
#member, FieldShape < decltype(TickRecord::member)> ::type, offsetof(TickRecord, member),     \
        FieldShape < decltype(TickRecord::member)> ::count, components, unit, frame, description, \
        outputs, log_name                                                                         \
  }

constexpr const char* kXyz = "x, y, z";
constexpr const char* kQuat = "qx, qy, qz, qw";
constexpr const char* kHb = "device base H_b";
constexpr const char* kRb = "robot base R_b";
constexpr const char* kRe = "end-effector R_e";
constexpr std::uint8_t kLogRaw = kInLog | kInRaw;

// Order: log.csv columns and /raw/ datasets are written in this order (the log's columns are
// the kInLog* fields in order), so it must not change; the rest follow.
constexpr std::array kFields = {
    TELEOP_TICK_FIELD(t, "", "s", "", "tick / rate_hz", kLogRaw, ""),
    TELEOP_TICK_FIELD(tick, "", "", "", "tick index", kInRaw, ""),
    TELEOP_TICK_FIELD(stylus, kXyz, "m", kHb, "stylus position (last valid sample)", kLogRaw, ""),
    TELEOP_TICK_FIELD(stylus_q, kQuat, "unit quaternion", kHb, "stylus orientation", kInRaw, ""),
    TELEOP_TICK_FIELD(p_h, kXyz, "m", kRb, "filtered desired position", kLogRaw, ""),
    TELEOP_TICK_FIELD(p_d, kXyz, "m", kRb, "reference after saturation", kLogRaw, ""),
    TELEOP_TICK_FIELD(p_c, kXyz, "m", kRb, "commanded compliant position", kLogRaw, ""),
    TELEOP_TICK_FIELD(p_ee, kXyz, "m", kRb, "measured end-effector position", kLogRaw, ""),
    TELEOP_TICK_FIELD(f_e, kXyz, "N", kRb, "measured contact force (gravity-compensated)", kLogRaw,
                      ""),
    TELEOP_TICK_FIELD(f_ee, kXyz, "N", kRe, "the same force in the end-effector frame", kLogRaw,
                      ""),
    TELEOP_TICK_FIELD(f_h, kXyz, "N", kHb, "force rendered on the device", kLogRaw, ""),
    TELEOP_TICK_FIELD(sat, kXyz, "", "", "per-axis saturation flags", kLogRaw, ""),
    TELEOP_TICK_FIELD(contact_state, "", "", "",
                      "ContactState: 0 no contact, 1 collision, 2 penetration, 3 saturation",
                      kLogRaw, ""),
    TELEOP_TICK_FIELD(engaged, "", "", "", "teleoperation engaged", kLogRaw, ""),
    TELEOP_TICK_FIELD(events, "", "", "", "RemoteEvent and SessionEvent bits (tick_record.h)",
                      kLogRaw, ""),
    TELEOP_TICK_FIELD(e_in, "", "J", "", "master port: cumulative energy into the network",
                      kInLogPassivity, "E_in"),
    TELEOP_TICK_FIELD(e_out, "", "J", "",
                      "master port: cumulative energy out of the network to the operator",
                      kInLogPassivity, "E_out"),
    TELEOP_TICK_FIELD(e_obs, "", "J", "", "master observer: budget - e_out (>= 0: passive)",
                      kInLogPassivity, "E_obs"),
    TELEOP_TICK_FIELD(e_diss, "", "J", "",
                      "master passivity controller: cumulative dissipated energy", kInLogPassivity,
                      "E_diss"),
    TELEOP_TICK_FIELD(alpha, "", "N s/m", "", "master passivity controller: damping this tick",
                      kInLogPassivity, "alpha"),
    TELEOP_TICK_FIELD(e_obs_remote, "", "J", "",
                      "tdpa remote observer, newest received (remote units)", kInLogPassivity,
                      "E_obs_remote"),
    TELEOP_TICK_FIELD(e_diss_remote, "", "J", "",
                      "tdpa remote controller: cumulative withheld energy", kInLogPassivity,
                      "E_diss_remote"),
    TELEOP_TICK_FIELD(tank_J, "", "J", "", "the feedback's energy tank (scenario D)", kInLogTank,
                      ""),
    TELEOP_TICK_FIELD(tip_surface, kXyz, "m", "contact surface",
                      "tool tip in the contact surface frame (trace.csv x, y)", 0, ""),
    TELEOP_TICK_FIELD(normal_force, "", "N", "",
                      "ground-truth normal force at the tip (trace.csv normal_force_N)", 0, ""),
    TELEOP_TICK_FIELD(joints, "", "rad", "joint space",
                      "measured joint positions, joint_count used (ACT /observations/qpos)", 0, ""),
    TELEOP_TICK_FIELD(joint_count, "", "", "", "joints used", 0, ""),
    TELEOP_TICK_FIELD(q_ee, kQuat, "unit quaternion", kRb,
                      "measured end-effector orientation (ACT /observations/ee_pose)", 0, ""),
    TELEOP_TICK_FIELD(q_c, kQuat, "unit quaternion", kRb, "commanded orientation (ACT /action)", 0,
                      ""),
    TELEOP_TICK_FIELD(m_ee, kXyz, "N m", kRe,
                      "raw wrist F/T torque (ACT /observations/ft_wrench tx, ty, tz)", 0, ""),
    TELEOP_TICK_FIELD(teleop_phase, "", "", "",
                      "TeleopPhase: 0 clutched, 1 aligning, 2 following (GUI)", 0, ""),
    TELEOP_TICK_FIELD(align_error, "", "rad", "", "alignment angle while the gate is on (GUI)", 0,
                      ""),
};

#undef TELEOP_TICK_FIELD

template <typename T>
T load(const unsigned char* p) noexcept {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <typename T>
void store(unsigned char* p, T v) noexcept {
  std::memcpy(p, &v, sizeof v);
}

}  // namespace

const char* to_string(FieldType t) noexcept {
  static constexpr const char* kNames[] = {"float64", "int64", "uint8", "uint32"};
  return kNames[static_cast<size_t>(t)];
}

std::span<const TickField> tick_fields() noexcept { return kFields; }

const TickField* find_tick_field(const std::string& name) noexcept {
  for (const TickField& f : kFields)
    if (name == f.name) return &f;
  return nullptr;
}

double tick_value(const TickRecord& r, const TickField& f, std::size_t c) noexcept {
  const auto* p =
      static_cast<const unsigned char*>(tick_field_data(r, f)) + c * field_type_size(f.type);
  switch (f.type) {
    case FieldType::kF64:
      return load<double>(p);
    case FieldType::kI64:
      return static_cast<double>(load<std::int64_t>(p));
    case FieldType::kU8:
      return load<std::uint8_t>(p);
    case FieldType::kU32:
      return load<std::uint32_t>(p);
  }
  return 0.0;
}

void set_tick_value(TickRecord& r, const TickField& f, std::size_t c, double x) noexcept {
  auto* p = reinterpret_cast<unsigned char*>(&r) + f.offset + c * field_type_size(f.type);
  switch (f.type) {
    case FieldType::kF64:
      return store(p, x);
    case FieldType::kI64:
      return store(p, static_cast<std::int64_t>(x));
    case FieldType::kU8:
      return store(p, static_cast<std::uint8_t>(x));
    case FieldType::kU32:
      return store(p, static_cast<std::uint32_t>(x));
  }
}

std::vector<std::string> component_names(const TickField& f) {
  std::vector<std::string> out;
  if (f.count == 1) return out;
  const std::string all = f.components;
  for (size_t start = 0; start < all.size();) {
    const size_t comma = std::min(all.find(", ", start), all.size());
    out.push_back(all.substr(start, comma - start));
    start = comma + 2;
  }
  for (size_t c = out.size(); c < f.count; ++c) out.push_back(std::to_string(c));
  return out;
}

std::vector<std::string> log_column_names(const TickField& f) {
  if (f.count == 1) return {*f.log_name ? f.log_name : f.name};
  std::vector<std::string> out;
  for (const std::string& c : component_names(f)) out.push_back(std::string(f.name) + "_" + c);
  return out;
}

std::string tick_fields_markdown() {
  std::string s =
      "| field | log.csv | HDF5 | dtype | unit | frame | description |\n"
      "|---|---|---|---|---|---|---|\n";
  const auto code = [](const std::string& x) { return x.empty() ? "—" : "`" + x + "`"; };
  const auto text = [](const char* x) { return *x ? std::string(x) : "—"; };
  for (const TickField& f : kFields) {
    std::string log;
    if (f.in(kInLog | kInLogPassivity | kInLogTank)) {
      const auto cols = log_column_names(f);
      log = cols.front() + (cols.size() > 1 ? " … " + cols.back() : "");
    }
    std::string where = f.in(kInLogPassivity) ? " (passivity on)"
                        : f.in(kInLogTank)    ? " (tank on)"
                                              : "";
    std::string dtype = to_string(f.type);
    if (f.count > 1) dtype += " × " + std::to_string(f.count);
    if (*f.components) dtype += " (" + std::string(f.components) + ")";
    s += "| `" + std::string(f.name) + "` | " + code(log) + where + " | " +
         code(f.in(kInRaw) ? "/raw/" + std::string(f.name) : "") + " | " + dtype + " | " +
         text(f.unit) + " | " + text(f.frame) + " | " + f.description + " |\n";
  }
  return s;
}

}  // namespace teleop
