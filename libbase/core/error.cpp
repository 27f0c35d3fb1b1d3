#include "base/core/error.hpp"

namespace base {

std::string FormatLocation(const std::string& file, int line, int column, const std::string& message) {
  std::string out;
  if (!file.empty()) out += file + ":";
  if (line > 0) {
    out += std::to_string(line) + ":";
    if (column > 0) out += std::to_string(column) + ":";
  }
  if (!out.empty()) out += " ";
  return out + message;
}

ParseError::ParseError(std::string file, int line, int column, const std::string& message)
    : std::runtime_error(FormatLocation(file, line, column, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      message_(message) {}

}  // namespace base
