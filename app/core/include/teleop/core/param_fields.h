#pragma once
/// \file Parameter fields: a block's parameter table whose entries also say where each value goes.
/// One declaration per parameter gives its name, unit, range, description, its default (the
/// initialiser of the member in the block's Params struct) and the member itself:
///
///   ParamFields<Params> fields() {
///     return {field("stiffness", "N/m", &Params::stiffness, 0.0, 1e5, "Haptic stiffness."),
///             choice_field("offset", &Params::keep_offset, {{"rescale", false}, {"keep", true}},
///                          "cosh(0) handling.")};
///   }
///   info.params = param_table(fields());                      // GUI, metadata, scenario writer
///   const Params p = read_params("measured_cosh", fields(), values);  // validated, then filled
///
/// The member's type gives the parameter type: double -> scalar, integers -> int, bool -> bool,
/// Vec3 -> vec3, Mat3 -> mat3, std::string -> string (path_field() for a path). Construction time
/// only (std::function, strings): never on a step() path.
#include <functional>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "teleop/core/param.h"

namespace teleop {

/// One parameter bound to a member of P.
template <class P>
struct ParamField {
  ParamSpec spec;                                    ///< name, type, unit, range, default, text
  std::function<void(const ParamValue&, P&)> store;  ///< writes a checked value into P
  std::function<ParamValue(const P&)> load;          ///< reads it back (check_params())
};

/// A block's parameters bound to its Params struct P, in table order.
template <class P>
using ParamFields = std::vector<ParamField<P>>;

/// Conversions between members and ParamValue (param_fields.cpp); `numbers` are already checked.
namespace param_io {
ParamValue value_of(double x);
ParamValue value_of(long long x);
ParamValue value_of(bool x);
ParamValue value_of(const Vec3& x);
ParamValue value_of(const Mat3& x);
ParamValue value_of(const std::string& x);
void assign(const ParamValue& v, double& x);
void assign(const ParamValue& v, long long& x);
void assign(const ParamValue& v, bool& x);
void assign(const ParamValue& v, Vec3& x);
void assign(const ParamValue& v, Mat3& x);
void assign(const ParamValue& v, std::string& x);

/// An integer member other than long long (int, std::int64_t, ...) goes through long long.
template <class T>
constexpr bool kOtherInteger =
    std::is_integral_v<T> && !std::is_same_v<T, bool> && !std::is_same_v<T, long long>;

template <class T>
ParamValue value_of_member(const T& x) {
  if constexpr (kOtherInteger<T>) {
    return value_of(static_cast<long long>(x));
  } else {
    return value_of(x);
  }
}

template <class T>
void assign_member(const ParamValue& v, T& x) {
  if constexpr (kOtherInteger<T>) {
    long long i = 0;
    assign(v, i);
    x = static_cast<T>(i);
  } else {
    assign(v, x);
  }
}

/// The ParamSpec of a numeric member type (scalar, int, vec3, mat3) with default `def`.
template <class T>
ParamSpec numeric_spec(std::string name, std::string unit, const T& def, double min, double max,
                       std::string description) {
  if constexpr (std::is_same_v<T, double>) {
    return scalar_param(std::move(name), std::move(unit), def, min, max, std::move(description));
  } else if constexpr (std::is_same_v<T, Vec3>) {
    return vec3_param(std::move(name), std::move(unit), def, min, max, std::move(description));
  } else if constexpr (std::is_same_v<T, Mat3>) {
    return mat3_param(std::move(name), std::move(unit), def, min, max, std::move(description));
  } else {
    static_assert(std::is_integral_v<T> && !std::is_same_v<T, bool>,
                  "field(): a numeric member is double, an integer, Vec3 or Mat3");
    return int_param(std::move(name), std::move(unit), static_cast<long long>(def),
                     static_cast<long long>(min), static_cast<long long>(max),
                     std::move(description));
  }
}

/// A field with `spec` that copies the value to and from `member` as it is.
template <class P, class T>
ParamField<P> direct(ParamSpec spec, T P::*member) {
  return {std::move(spec), [member](const ParamValue& v, P& p) { assign_member(v, p.*member); },
          [member](const P& p) { return value_of_member(p.*member); }};
}
}  // namespace param_io

/// A numeric parameter (double, integer, Vec3 or Mat3 member) in [min, max] (every element).
template <class P, class T>
ParamField<P> field(std::string name, std::string unit, T P::*member, double min, double max,
                    std::string description) {
  return param_io::direct(param_io::numeric_spec(std::move(name), std::move(unit), P{}.*member, min,
                                                 max, std::move(description)),
                          member);
}

/// A true/false parameter.
template <class P>
ParamField<P> field(std::string name, bool P::*member, std::string description) {
  return param_io::direct(bool_param(std::move(name), P{}.*member, std::move(description)), member);
}

/// A text parameter; with `choices`, one of them.
template <class P>
ParamField<P> field(std::string name, std::string P::*member, std::vector<std::string> choices,
                    std::string description) {
  return param_io::direct(
      string_param(std::move(name), P{}.*member, std::move(choices), std::move(description)),
      member);
}

/// A file path parameter (relative paths resolve against the scenario file).
template <class P>
ParamField<P> path_field(std::string name, std::string P::*member, std::string description) {
  return param_io::direct(path_param(std::move(name), P{}.*member, std::move(description)), member);
}

/// A string parameter with fixed choices, each standing for a value of `member` (an enum, a
/// bool, ...). The default is the choice of P{}'s value; the first choice of a value wins when
/// several stand for it.
template <class P, class T>
ParamField<P> choice_field(std::string name, T P::*member,
                           std::vector<std::pair<std::string, std::type_identity_t<T>>> choices,
                           std::string description) {
  std::vector<std::string> names;
  const std::string* def = nullptr;
  for (const auto& [text, value] : choices) {
    names.push_back(text);
    if (def == nullptr && value == P{}.*member) def = &text;
  }
  if (def == nullptr) {
    throw std::logic_error("choice_field('" + name + "'): the default value has no choice");
  }
  ParamSpec spec = string_param(std::move(name), *def, std::move(names), std::move(description));
  return {std::move(spec),
          [member, choices](const ParamValue& v, P& p) {
            for (const auto& [text, value] : choices)
              if (text == v.text) p.*member = value;
          },
          [member, choices](const P& p) {
            for (const auto& [text, value] : choices)
              if (value == p.*member) return param_io::value_of(text);
            return param_io::value_of(std::string("<no choice>"));
          }};
}

/// `f` marked live (ParamSpec::live): a running session may change it between two ticks.
///   live(field("stiffness", "N/m", &Params::stiffness, 0.0, 1e5, "Haptic stiffness."))
template <class P>
ParamField<P> live(ParamField<P> f) {
  f.spec.live = true;
  return f;
}

/// The fields of the `member` struct of Outer, as fields of Outer (same names and specs).
template <class Outer, class Inner>
ParamFields<Outer> nested(Inner Outer::*member, const ParamFields<Inner>& inner) {
  ParamFields<Outer> out;
  for (const ParamField<Inner>& f : inner) {
    ParamField<Outer> g;
    g.spec = f.spec;
    g.store = [member, store = f.store](const ParamValue& v, Outer& o) { store(v, o.*member); };
    if (f.load) g.load = [member, load = f.load](const Outer& o) { return load(o.*member); };
    out.push_back(std::move(g));
  }
  return out;
}

/// `parts` one after the other.
template <class P>
ParamFields<P> join(std::initializer_list<ParamFields<P>> parts) {
  ParamFields<P> out;
  for (const ParamFields<P>& part : parts) out.insert(out.end(), part.begin(), part.end());
  return out;
}

/// The specs of `fields`, in order: what BlockInfo::params holds.
template <class P>
ParamTable param_table(const ParamFields<P>& fields) {
  ParamTable out;
  out.reserve(fields.size());
  for (const ParamField<P>& f : fields) out.push_back(f.spec);
  return out;
}

/// Writes the value of every field from `resolved` (complete and checked, e.g. the result of
/// resolve_params()) into `out`; members without a field keep their value.
template <class P>
void store_params(const ParamFields<P>& fields, const ParamValues& resolved, P& out) {
  for (const ParamField<P>& f : fields) {
    const ParamValue& v = resolved.get(f.spec.name);  // throws "parameter '<key>' is not set"
    try {
      f.store(v, out);
    } catch (const ConfigError& e) {
      throw ConfigError("parameter '" + f.spec.name + "' " + e.what());
    }
  }
}

/// The values of every field from `resolved` (complete and checked), stored into a copy of
/// `init` (store_params() returning the result).
template <class P>
P stored_params(const ParamFields<P>& fields, const ParamValues& resolved, P init = P{}) {
  store_params(fields, resolved, init);
  return init;
}

/// resolve_params(block, param_table(fields), values) (unknown keys, ranges, choices; missing
/// keys take their defaults; throws ConfigError "<block>: parameter '<key>': <reason>"), then
/// the values stored into a copy of `init`.
template <class P>
P read_params(const std::string& block, const ParamFields<P>& fields, const ParamValues& values,
              P init = P{}) {
  return stored_params(fields, resolve_params(block, param_table(fields), values), std::move(init));
}

/// Checks the members of `p` that have a field against their spec, for a constructor taking a
/// Params built in code; throws ConfigError "<block>: parameter '<key>': <reason>".
template <class P>
void check_params(const std::string& block, const ParamFields<P>& fields, const P& p) {
  for (const ParamField<P>& f : fields) {
    if (!f.load) continue;
    const std::string why = check_value(f.spec, f.load(p));
    if (!why.empty()) throw ConfigError(block + ": parameter '" + f.spec.name + "': " + why);
  }
}

}  // namespace teleop
