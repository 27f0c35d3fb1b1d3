#pragma once
/// @file
/// External loads on the model's bodies over time (docs/requirements.md §5): each force from an OpenSim
/// ExternalLoads setup — force, point of application and torque columns of a data table,
/// expressed in ground or a body, applied to a body — interpolated at any time by natural
/// cubic splines of the data columns.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "msk/core/table.hpp"
#include "msk/id/external_load_spec.hpp"
#include "msk/model/function.hpp"
#include "msk/model/kinematics.hpp"
#include "msk/model/model.hpp"

namespace msk {

/// One external force at one instant, in ground: force F at point P, plus a free torque.
struct AppliedLoad {
  int body = 0;
  Eigen::Vector3d force{0, 0, 0}, point{0, 0, 0}, torque{0, 0, 0};
};

class ExternalLoadSet {
 public:
  ExternalLoadSet() = default;
  /// Resolves bodies and columns. `file` names the data file in errors. Throws ParseError
  /// for unknown bodies or frames and missing columns.
  ExternalLoadSet(const Model& model, const ExternalLoads& loads, const Table& data, const std::string& file);

  bool empty() const { return forces_.empty(); }
  double start() const { return t0_; }
  double end() const { return t1_; }

  /// The loads at time t with the body poses ws.X_GB (for frames other than ground).
  void At(double t, const KinematicsWorkspace& ws, std::vector<AppliedLoad>& out) const;

 private:
  struct Force {
    int body = 0, force_frame = 0, point_frame = 0;  // body indices, 0 = ground
    std::vector<Function> f, p, tq;                  // 3 each; empty = absent
  };
  std::vector<Force> forces_;
  double t0_ = 0, t1_ = 0;
};

}  // namespace msk
