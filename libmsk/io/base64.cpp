#include "msk/io/base64.hpp"

#include <array>

namespace msk {
namespace {
constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

std::array<int, 256> DecodeTable() {
  std::array<int, 256> t{};
  t.fill(-1);
  for (int i = 0; i < 64; ++i) t[static_cast<unsigned char>(kAlphabet[i])] = i;
  return t;
}
}  // namespace

bool DecodeBase64(const char* text, std::size_t n, std::vector<std::uint8_t>& out) {
  static const std::array<int, 256> table = DecodeTable();
  unsigned int group = 0;
  int filled = 0, padding = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    int v = 0;
    if (c == '=') {
      ++padding;
    } else {
      if (padding > 0) return false;  // data after padding inside a group
      v = table[c];
      if (v < 0) return false;
    }
    group = (group << 6) | static_cast<unsigned int>(v);
    if (++filled == 4) {
      if (padding > 2) return false;
      out.push_back(static_cast<std::uint8_t>(group >> 16));
      if (padding < 2) out.push_back(static_cast<std::uint8_t>(group >> 8));
      if (padding < 1) out.push_back(static_cast<std::uint8_t>(group));
      group = 0;
      filled = 0;
      padding = 0;
    }
  }
  return filled == 0;
}

std::string EncodeBase64(const std::uint8_t* data, std::size_t n) {
  std::string s;
  s.reserve((n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3) {
    const unsigned int b0 = data[i], b1 = i + 1 < n ? data[i + 1] : 0u, b2 = i + 2 < n ? data[i + 2] : 0u;
    const unsigned int g = (b0 << 16) | (b1 << 8) | b2;
    s += kAlphabet[(g >> 18) & 63];
    s += kAlphabet[(g >> 12) & 63];
    s += i + 1 < n ? kAlphabet[(g >> 6) & 63] : '=';
    s += i + 2 < n ? kAlphabet[g & 63] : '=';
  }
  return s;
}

}  // namespace msk
