#pragma once
/// @file
/// Error type of libphri: base::ParseError (libbase/include/base/core/error.hpp), the type
/// msk::ParseError also names. what() is "file:line:column: message" with the unknown parts
/// left out.

#include "base/core/error.hpp"

namespace phri {

using base::ParseError;

}  // namespace phri
