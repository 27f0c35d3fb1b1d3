#pragma once
/// @file
/// The Simbody multibody system of a Model (docs/requirements.md §1): every joint with coordinates becomes a
/// MobilizedBody::FunctionBased (OpenSim's CustomJoint mapping: the six TransformAxis
/// functions of the mobilizer's q), joints without coordinates become welds, couplers become
/// Constraint::CoordinateCoupler, locked coordinates are prescribed at their value, and
/// gravity is a uniform gravity force. Used by the dynamics (inverse dynamics, SO).

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "msk/model/model.hpp"

namespace SimTK {
class MultibodySystem;
class SimbodyMatterSubsystem;
class State;
}  // namespace SimTK

namespace msk {

class SimbodySystem {
 public:
  /// Builds and realizes the topology. Throws std::invalid_argument for a joint whose
  /// rotation or translation axes cannot be made independent.
  explicit SimbodySystem(const Model& model);
  ~SimbodySystem();
  SimbodySystem(const SimbodySystem&) = delete;
  SimbodySystem& operator=(const SimbodySystem&) = delete;

  const SimTK::MultibodySystem& system() const;
  const SimTK::SimbodyMatterSubsystem& matter() const;
  /// A default state of the system (topology realized, model defaults applied).
  const SimTK::State& default_state() const;

  /// Index in the Simbody State's q (and u) of model coordinate i.
  int state_index(int coordinate) const { return state_index_[coordinate]; }
  /// Mobilized body index (as int) of model body b.
  int mobilized_body(int body) const { return mobod_of_body_[body]; }

  /// Sets the state's q from model coordinates q (size nq) and its u from u (size nq, may be
  /// empty for zero speeds), then realizes to the Velocity stage.
  void SetState(SimTK::State& state, const Eigen::Ref<const Eigen::VectorXd>& q,
                const Eigen::Ref<const Eigen::VectorXd>& u) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<int> state_index_;
  std::vector<int> mobod_of_body_;
};

}  // namespace msk
