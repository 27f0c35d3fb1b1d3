#pragma once
/// @file
/// Activations static optimisation holds instead of solving for (docs/requirements.md §6, thesis
/// §5.3.6): the grip override of FDP and EDC, from a table over time (msk-emg apply-grip) or one
/// value for the whole motion.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "msk/core/table.hpp"

namespace msk {

class HeldActivations {
 public:
  /// Nothing held.
  HeldActivations() = default;
  /// The table's columns name actuators (muscles or reserves) of `actuators`; every value must
  /// be in [0, 1]. Throws ParseError naming `file` for an unknown column or a value outside.
  HeldActivations(const Table& table, const std::vector<std::string>& actuators, const std::string& file);
  /// `value` for each of `held` that is among `actuators` (the others are ignored).
  static HeldActivations Constant(const std::vector<std::string>& actuators, const std::vector<std::string>& held, double value);

  bool empty() const { return columns_.empty(); }
  /// Per actuator: the held activation at t (linear in the table), NaN where free. Throws
  /// ParseError when the table does not cover t.
  Eigen::VectorXd At(double t) const;

 private:
  std::string file_;
  Table table_;
  std::vector<int> columns_;  ///< actuator of each table column
  size_t size_ = 0;
  bool constant_ = false;
  Eigen::VectorXd value_;  ///< the constant case
};

}  // namespace msk
