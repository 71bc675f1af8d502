#pragma once
/// \file The message of an expected exception, for tests that check what an error says.
///
///   EXPECT_NE(error_text<ConfigError>([&] { make(v); }).find("gain"), std::string::npos);
#include <string>
#include <utility>

namespace teleop::test {

/// The what() of the `E` that `f()` throws; `if_none` when it throws nothing (other exceptions
/// propagate and fail the test).
template <class E, class F>
std::string error_text(F&& f, std::string if_none = "") {
  try {
    std::forward<F>(f)();
  } catch (const E& e) {
    return e.what();
  }
  return if_none;
}

}  // namespace teleop::test
