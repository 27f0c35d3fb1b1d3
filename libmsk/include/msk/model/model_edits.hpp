#pragma once
/// @file
/// The model edits the thesis applies before analysis (seed §5.1, §5.3.6, Appendix A). Each
/// takes a model and returns the edited copy; names that are not in the model throw
/// std::invalid_argument listing the valid names.

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "msk/model/model.hpp"

namespace msk {

/// Locks each named coordinate at the given value (rad or m): it leaves IK and SO and stays there.
Model LockCoordinates(Model model, const std::map<std::string, double>& values);
/// Removes the named muscles.
Model RemoveMuscles(Model model, const std::vector<std::string>& names);
/// Keeps only the named muscles (each must exist), in the model's order.
Model KeepMuscles(Model model, const std::vector<std::string>& names);
/// Replaces a body's mass (kg), mass centre (m, in B) and inertia about the mass centre (kg·m², in B).
Model SetBodyMassProperties(Model model, const std::string& body, double mass, const Eigen::Vector3d& mass_center,
                            const Eigen::Matrix3d& inertia);
/// The bodies lighter than `mass_below` (kg) that are not ground: placeholders that only carry
/// a joint's extra frames. MoBL-ARMS has four (clavphant, scapphant, humphant, humphant1), each
/// 0.1 g with 1 kg·m² principal inertias, a radius of gyration of 100 m.
std::vector<std::string> PlaceholderBodies(const Model& model, double mass_below = 1e-3);
/// Seed §5.1 (modification 1): the thesis set the mass properties of the bodies it did not
/// take from anthropometry to 1e-8. Here every placeholder body (PlaceholderBodies) gets mass
/// `value` (kg) and principal inertias `value` (kg·m²) about its mass centre. On MoBL-ARMS
/// this removes ~1 kg·m² about the shoulder's elevation axes, which otherwise dominates the
/// shoulder torques of any accelerating arm.
Model SetPlaceholderMassProperties(Model model, double value, double mass_below = 1e-3);
/// Welds the named joints at the model's default pose: each becomes a WeldJoint whose parent
/// frame carries the joint's default transform, and its coordinates leave the model. What
/// referred to them follows their default values: a coupler they drove locks its dependent
/// coordinate there, a conditional path point stays if it was active, a moving path point is
/// fixed where it was; coordinate actuators and limit forces on them are removed.
Model WeldJoints(const Model& model, const std::vector<std::string>& joints);

// Scaling (OpenSim's rules, with the muscle lengths) is msk/scale/model_scaling.hpp; the thesis'
// arm model msk/scale/thesis_arm.hpp.

}  // namespace msk
