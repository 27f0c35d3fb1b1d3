#include "base/core/number_text.hpp"

#include <cstdio>

namespace base {

std::string FormatSignificant(double value, int digits) {
  char b[48];  // 17 digits, sign, point, exponent: well under 48
  std::snprintf(b, sizeof b, "%.*g", digits, value);
  return b;
}

}  // namespace base
