#pragma once
// Line-oriented reading shared by the text table readers (.sto/.mot, .trc, .csv): every
// token remembers its line and column so that errors can point at it.

#include <string>
#include <string_view>
#include <vector>

#include "base/core/error.hpp"

namespace base::internal {

struct Token {
  std::string_view text;
  int column = 0;  // 1-based character column of the token's first character
};

/// The whole file in memory, split into lines (CR LF and LF both end a line).
class TextLines {
 public:
  /// Reads `path`; throws ParseError if it cannot be opened or holds binary data (a NUL byte).
  explicit TextLines(const std::string& path);
  /// For in-memory text (tests, streams); `name` is used in error messages.
  TextLines(std::string name, std::string content);

  const std::string& file() const { return file_; }
  int size() const { return static_cast<int>(lines_.size()); }
  /// Line `i`, 0-based index; error messages use i + 1.
  std::string_view line(int i) const { return lines_[i]; }

  [[noreturn]] void Fail(int i_line, int column, const std::string& message) const {
    throw ParseError(file_, i_line + 1, column, message);
  }

 private:
  void Split();
  std::string file_;
  std::string content_;
  std::vector<std::string_view> lines_;
};

/// Splits on every tab, keeping empty fields (TRC marks missing markers with empty cells).
std::vector<Token> SplitTabs(std::string_view line);
/// Splits on runs of blanks and tabs, dropping empty fields.
std::vector<Token> SplitWhitespace(std::string_view line);
/// Splits on commas, keeping empty fields and trimming blanks around each.
std::vector<Token> SplitCommas(std::string_view line);
std::string_view Trim(std::string_view s);

/// Parses a whole token as a double ("nan", "NaN", "inf" accepted); throws ParseError naming
/// the line and column otherwise. `what` names the field in the message.
double ParseNumber(const TextLines& lines, int i_line, const Token& token, const char* what = "value");
/// Parses a token as an integer; throws ParseError otherwise.
long ParseInteger(const TextLines& lines, int i_line, const Token& token, const char* what = "value");

}  // namespace base::internal
