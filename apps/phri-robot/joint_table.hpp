#pragma once
// Joint-state tables of phri-robot in either layout: CSV with an `id` column (the Pinocchio
// reference cases) or an OpenSim-style .sto/.mot with a time column (robot logs, docs/requirements.md §8).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "phri/robot/robot_model.hpp"

namespace phri_robot {

struct Samples {
  std::string file;
  bool timed = false;     // .sto/.mot: `keys` are times; CSV: `keys` are ids
  Eigen::VectorXd keys;   // one per row
  Eigen::MatrixXd values; // rows x columns asked for
};

bool IsStorage(const std::string& path);

/// The columns <prefix><joint name> of every model joint, in model order (rad).
Samples ReadJointColumns(const std::string& path, const phri::RobotModel& model, const std::string& prefix);

/// The named columns, in the order given.
Samples ReadColumns(const std::string& path, const std::vector<std::string>& names);

/// Writes `values` with the keys of `like` (id or time column) atomically; .sto when `path`
/// is .sto/.mot, else CSV.
void WriteSamples(const std::string& path, const Samples& like, const std::vector<std::string>& labels,
                  const Eigen::MatrixXd& values, const std::string& table_name);

/// Throws a ParseError naming the file unless the keys of a timed table increase strictly.
void RequireIncreasingTime(const Samples& s);

}  // namespace phri_robot
