#pragma once
/// @file
/// Error types of libmsk (docs/style.md §5): input errors carry where in which file they were
/// found (base::ParseError, shared with libphri: libbase/include/base/core/error.hpp); API misuse
/// throws std::invalid_argument; numerical failure is data (see status.hpp).

#include "base/core/error.hpp"

namespace msk {

using base::FormatLocation;
using base::ParseError;

}  // namespace msk
