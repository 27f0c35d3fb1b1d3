#pragma once
/// @file
/// The error every library of the toolkit throws for bad input (docs/style.md §5): it carries
/// where in which file the problem was found; API misuse throws std::invalid_argument; numerical
/// failure is data, not an exception. libmsk and libphri name it msk::ParseError and
/// phri::ParseError: one type, so one handler catches what either throws.

#include <stdexcept>
#include <string>

namespace base {

/// A bad input file or value: names the file, the 1-based line and column when known (0 when
/// not), and what is wrong. what() is "file:line:column: message", dropping the parts not known.
class ParseError : public std::runtime_error {
 public:
  ParseError(std::string file, int line, int column, const std::string& message);
  /// An input error not tied to one place in a file (line and column unknown).
  ParseError(std::string file, const std::string& message) : ParseError(std::move(file), 0, 0, message) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  /// The message without the location prefix.
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string message_;
};

/// Formats "file:line:column: message" with the unknown parts left out.
std::string FormatLocation(const std::string& file, int line, int column, const std::string& message);

}  // namespace base
