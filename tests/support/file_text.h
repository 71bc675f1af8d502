#pragma once
/// \file A whole file as a string, for tests that compare or search what a run wrote.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace teleop::test {

/// The bytes of the file at `path` ("" when it cannot be read).
inline std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace teleop::test
