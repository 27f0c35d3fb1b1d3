#pragma once
/// @file
/// msk's names for least-squares and stepwise linear models (libbase: base/stats/linear_regression.hpp).

#include "base/stats/linear_regression.hpp"

namespace msk {

using base::Term;
using base::LinearModel;
using base::FitLinearModel;
using base::StepwiseOptions;
using base::StepwiseResult;
using base::StepwiseLinearModel;
using base::TermName;

}  // namespace msk
