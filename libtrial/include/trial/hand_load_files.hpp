#pragma once
// The load on the person's hand as OpenSim reads it: an ExternalLoads setup and its data file
// (force, point, torque columns in ground, applied to the hand body). Written by phri-robot
// hand-load, phri-sim (the truth) and msk-trial, read by msk-id and msk-so.

#include <Eigen/Core>
#include <string>

#include "msk/io/atomic_file.hpp"
#include "msk/core/table.hpp"

namespace trial {

/// hand_load_ExternalLoads.xml -> hand_load.mot; loads.xml -> loads.mot.
std::string HandLoadDataFileFor(const std::string& setup);

/// The data table: time, then hand_force_v{x,y,z}, hand_force_p{x,y,z}, hand_torque_{x,y,z}.
msk::Table HandLoadTable(const Eigen::VectorXd& time, const Eigen::MatrixXd& force, const Eigen::MatrixXd& point, const Eigen::MatrixXd& torque);

/// Stages the setup (at `setup`) and its data file beside it, the load applied to `body`.
void StageHandLoad(msk::StagedOutputs& out, const std::string& setup, const std::string& body, const msk::Table& data);

}  // namespace trial
