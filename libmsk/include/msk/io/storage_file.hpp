#pragma once
/// @file
/// msk's names for OpenSim's Storage files (.sto/.mot), read and written by libbase
/// (base/io/storage_file.hpp).

#include "base/io/storage_file.hpp"
#include "msk/core/table.hpp"

namespace msk {

using base::ParseStorage;
using base::ReadStorage;
using base::WriteStorage;

}  // namespace msk
