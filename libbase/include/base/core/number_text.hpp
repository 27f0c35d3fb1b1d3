#pragma once
/// @file
/// A number as text with a given count of significant digits — printf's "%.*g", which is also
/// what an ostream prints at that precision — for reports, summaries and tables (17 digits:
/// the double exactly, so that a file reproduces the computation).

#include <string>

namespace base {

std::string FormatSignificant(double value, int digits);

}  // namespace base
