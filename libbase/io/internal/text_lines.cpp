#include "io/internal/text_lines.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace base::internal {

TextLines::TextLines(const std::string& path) : file_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, "cannot open file for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  content_ = buffer.str();
  Split();
}

TextLines::TextLines(std::string name, std::string content) : file_(std::move(name)), content_(std::move(content)) {
  Split();
}

void TextLines::Split() {
  std::string_view all(content_);
  size_t start = 0;
  int i_line = 0;
  while (start < all.size()) {
    size_t end = all.find('\n', start);
    if (end == std::string_view::npos) end = all.size();
    std::string_view line = all.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const size_t nul = line.find('\0');
    if (nul != std::string_view::npos)
      throw ParseError(file_, i_line + 1, static_cast<int>(nul) + 1, "binary data (NUL byte) in a text file");
    lines_.push_back(line);
    start = end + 1;
    ++i_line;
  }
}

std::vector<Token> SplitTabs(std::string_view line) {
  std::vector<Token> out;
  size_t start = 0;
  while (true) {
    const size_t end = line.find('\t', start);
    const size_t stop = end == std::string_view::npos ? line.size() : end;
    std::string_view raw = line.substr(start, stop - start);
    const size_t lead = raw.find_first_not_of(' ');
    Token t;
    t.text = Trim(raw);
    t.column = static_cast<int>(start + (lead == std::string_view::npos ? 0 : lead)) + 1;
    out.push_back(t);
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return out;
}

std::vector<Token> SplitWhitespace(std::string_view line) {
  std::vector<Token> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i >= line.size()) break;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    out.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return out;
}

std::vector<Token> SplitCommas(std::string_view line) {
  std::vector<Token> out;
  size_t start = 0;
  while (true) {
    const size_t end = line.find(',', start);
    const size_t stop = end == std::string_view::npos ? line.size() : end;
    std::string_view raw = line.substr(start, stop - start);
    const size_t lead = raw.find_first_not_of(" \t");
    out.push_back({Trim(raw), static_cast<int>(start + (lead == std::string_view::npos ? 0 : lead)) + 1});
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return out;
}

std::string_view Trim(std::string_view s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

double ParseNumber(const TextLines& lines, int i_line, const Token& token, const char* what) {
  const std::string text(token.text);
  if (text.empty()) lines.Fail(i_line, token.column, std::string("empty ") + what + "; expected a number");
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size())
    lines.Fail(i_line, token.column, std::string("non-numeric ") + what + " '" + text + "'; expected a number");
  // strtod reports ERANGE for subnormal results too; only overflow to infinity is an error.
  if (errno == ERANGE && std::isinf(v))
    lines.Fail(i_line, token.column, std::string(what) + " '" + text + "' is out of the range of a double");
  return v;
}

long ParseInteger(const TextLines& lines, int i_line, const Token& token, const char* what) {
  const std::string text(token.text);
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
    lines.Fail(i_line, token.column, std::string("bad ") + what + " '" + text + "'; expected an integer");
  return v;
}

}  // namespace base::internal
