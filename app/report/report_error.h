#pragma once
/// \file The one exception type of teleop-report: bad or unreadable input, with the file (and
/// line, when known) in the message. main() prints it and exits with 2.
#include <stdexcept>
#include <string>

namespace teleop::report {

/// Input error; what() reads "path:line: message" or "path: message".
class ReportError : public std::runtime_error {
 public:
  /// An error about `path` as a whole (line 0) or about line `line` of it.
  ReportError(const std::string& path, int line, const std::string& message)
      : std::runtime_error(line > 0 ? path + ":" + std::to_string(line) + ": " + message
                                    : path + ": " + message) {}
};

}  // namespace teleop::report
