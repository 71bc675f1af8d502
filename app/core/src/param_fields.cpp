#include "teleop/core/param_fields.h"

#include <cmath>

namespace teleop::param_io {

namespace {
ParamValue numbers(ParamType type, std::vector<double> n) {
  ParamValue v;
  v.type = type;
  v.numbers = std::move(n);
  return v;
}
}  // namespace

ParamValue value_of(double x) { return numbers(ParamType::kScalar, {x}); }
ParamValue value_of(long long x) { return numbers(ParamType::kInt, {static_cast<double>(x)}); }
ParamValue value_of(bool x) { return numbers(ParamType::kBool, {x ? 1.0 : 0.0}); }
ParamValue value_of(const Vec3& x) { return numbers(ParamType::kVec3, {x.x(), x.y(), x.z()}); }

ParamValue value_of(const Mat3& x) {
  std::vector<double> n;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) n.push_back(x(r, c));
  return numbers(ParamType::kMat3, std::move(n));
}

ParamValue value_of(const std::string& x) {
  ParamValue v;
  v.type = ParamType::kString;
  v.text = x;
  return v;
}

namespace {
/// The numbers of `v`, which must hold `count` (a value not checked against its spec otherwise).
const std::vector<double>& expect(const ParamValue& v, std::size_t count) {
  if (v.numbers.size() != count) {
    throw ConfigError("holds " + std::to_string(v.numbers.size()) + " number(s), expected " +
                      std::to_string(count));
  }
  return v.numbers;
}
}  // namespace

void assign(const ParamValue& v, double& x) { x = expect(v, 1)[0]; }
void assign(const ParamValue& v, long long& x) { x = std::llround(expect(v, 1)[0]); }
void assign(const ParamValue& v, bool& x) { x = expect(v, 1)[0] != 0.0; }

void assign(const ParamValue& v, Vec3& x) {
  const auto& n = expect(v, 3);
  x = Vec3(n[0], n[1], n[2]);
}

void assign(const ParamValue& v, Mat3& x) {
  const auto& n = expect(v, 9);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) x(r, c) = n[static_cast<std::size_t>(3 * r + c)];
}

void assign(const ParamValue& v, std::string& x) { x = v.text; }

}  // namespace teleop::param_io
