#pragma once
/// @file
/// A trained pHRIP model on disk (JSON), what `phri-mp train` writes and `phri-mp infer` and
/// `msk-trial --intent-model` read. It holds everything inference needs to rebuild the same
/// model:
/// - the options (DMP basis, gains and rate, learner, force samples z, ridge);
/// - the demonstrations themselves (positions and forces on the robot clock, one movement each);
/// - the phase reference (the demonstrations time-normalised and averaged);
/// - the observation variances.
/// Rebuilding the Gaussian over θ from the demonstrations on load takes milliseconds and is
/// exact. A file of θ vectors would lose the demonstrations a later retraining needs.

#include <Eigen/Core>
#include <iosfwd>
#include <string>
#include <vector>

#include "phri/mp/phase_reference.hpp"  // PhaseReference, for the files' readers
#include "phri/mp/phrip.hpp"

namespace phri {

struct PhripModelFile {
  PhripOptions options;
  std::vector<std::string> position_labels;  ///< e.g. x, y (m, robot world)
  std::vector<std::string> force_labels;     ///< e.g. fx, fy (N, on the hand)
  double force_variance = 1;                 ///< σ² of the forces, N²
  double trajectory_variance = 1e-6;         ///< σ² of the positions, m²
  Eigen::MatrixXd reference;                 ///< phase reference, r x n
  std::vector<std::string> demonstration_names;
  std::vector<PhripDemonstration> demonstrations;
};

void WritePhripModel(std::ostream& out, const PhripModelFile& model);
/// Throws phri::ParseError naming the file (and line and column for JSON syntax) and what is wrong.
PhripModelFile ReadPhripModel(const std::string& path);

}  // namespace phri
