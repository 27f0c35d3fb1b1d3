#pragma once
/// @file
/// msk's name for the toolkit's time-series table (libbase: base/io/table.hpp), which libphri
/// reads and writes too.

#include "base/io/table.hpp"

namespace msk {

using base::Table;

}  // namespace msk
