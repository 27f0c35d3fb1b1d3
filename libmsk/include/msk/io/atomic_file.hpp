#pragma once
/// @file
/// msk's names for libbase's whole-or-nothing outputs (base/io/atomic_file.hpp).

#include "base/io/atomic_file.hpp"

namespace msk {

using base::StagedOutputs;
using base::WriteFileAtomically;
using base::WriteTextFilesTogether;

}  // namespace msk
