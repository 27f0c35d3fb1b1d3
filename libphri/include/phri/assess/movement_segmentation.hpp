#pragma once
/// @file
/// Where a reach starts and ends, from the endpoint speed (thesis §4.5: 2.5 cm/s; §4.1.1 for
/// Fitts' movement times): the movement is the stretch around the speed peak during which the
/// speed stays above the threshold.

#include <Eigen/Core>

namespace phri {

struct MovementSegment {
  bool found = false;  ///< false when the speed never reaches the start threshold
  int start = 0;       ///< first sample at or above the start threshold, before the peak
  int end = 0;         ///< last sample at or above the end threshold, after the peak
  int peak = 0;        ///< sample of the peak speed
};

/// speed: endpoint speed per sample (m/s). Walks back from the peak to the first sample of the
/// supra-threshold run containing it, and forward to its last sample.
MovementSegment SegmentMovement(const Eigen::Ref<const Eigen::VectorXd>& speed, double start_threshold = 0.025,
                                double end_threshold = 0.025);

/// Speeds |ṗ| of a sampled path (rows = samples, columns = x, y[, z]) at times t, by central
/// differences inside and one-sided differences at the ends.
Eigen::VectorXd PathSpeed(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::MatrixXd>& path);

}  // namespace phri
