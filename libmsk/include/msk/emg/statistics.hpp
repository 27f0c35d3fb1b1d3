#pragma once
/// @file
/// msk's names for the grip analysis' correlations and ANOVA (libbase: base/stats/statistics.hpp).

#include "base/stats/statistics.hpp"

namespace msk {

using base::Median;
using base::Correlation;
using base::Pearson;
using base::Spearman;
using base::Ranks;
using base::Anova;
using base::OneWayAnova;

}  // namespace msk
