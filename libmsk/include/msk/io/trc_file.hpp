#pragma once
/// @file
/// msk's names for TRC marker files, read and written by libbase (base/io/trc_file.hpp).

#include "base/io/trc_file.hpp"

namespace msk {

using base::LengthUnit;
using base::MarkerTable;
using base::MetresPer;
using base::ParseLengthUnit;
using base::ParseTrc;
using base::ReadTrc;
using base::to_string;
using base::WriteTrc;

}  // namespace msk
