#pragma once
/// @file
/// Error type of libphri, the same contract as msk::ParseError (libphri does not depend on
/// libmsk): what() is "file:line:column: message" with the unknown parts left out.

#include <stdexcept>
#include <string>

namespace phri {

class ParseError : public std::runtime_error {
 public:
  ParseError(std::string file, int line, int column, const std::string& message);
  ParseError(std::string file, const std::string& message) : ParseError(std::move(file), 0, 0, message) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string message_;
};

}  // namespace phri
