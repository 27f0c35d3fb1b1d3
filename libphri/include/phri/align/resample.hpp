#pragma once
/// @file
/// Linear resampling of a path to n samples equally spaced in normalised time (phase): what the
/// phase reference of pHRIP averages, and how generated and true continuations are put on one
/// grid before they are compared.

#include <Eigen/Core>

namespace phri {

/// Row k of the result is the path at phase k/(n−1), linear between the rows around it. A
/// single-row path is repeated.
Eigen::MatrixXd ResampleRows(const Eigen::Ref<const Eigen::MatrixXd>& x, int n);

}  // namespace phri
