#pragma once
/// @file
/// A trial's files → one animated .glb (msk-view): the model and its motion, with what else is
/// given — activations (.sto, e.g. msk-so's), experimental markers (.trc), external loads
/// (OpenSim ExternalLoads .xml), the robot (URDF + joint angles .sto + its placement in the
/// arm's ground, and the handle .json). Or a coupled trial by its manifest and msk-trial's
/// output folder, which name all of these.

#include <array>
#include <string>
#include <vector>

#include "view/glb_writer.hpp"
#include "view/trial_scene.hpp"

namespace view {

struct ExportInputs {
  std::string model, coordinates;           ///< required: .osim and .mot/.sto
  std::string activations, markers, external_loads;
  std::string robot, robot_joints, handle;  ///< URDF, joint angles (columns by joint name), handle .json
  std::array<double, 6> robot_in_ground{0, 0, 0, 0, 0, 0};  ///< x y z roll pitch yaw (trial/placement.hpp)
  std::string tip_link = "right_hand";
  std::vector<std::string> geometry_dirs;   ///< beside the defaults (msk::FindMeshFile)
  double rate = 0;                          ///< Hz to resample at; 0: the motion's own frames
  SceneOptions scene;
};

/// The folders searched for bone meshes after the model's own: $MSK_GEOMETRY_PATH (':'
/// separated), the toolkit's bundled models/geometry (source tree, or share/msk/geometry
/// installed). BuildTrialScene appends them to ExportInputs::geometry_dirs.
std::vector<std::string> DefaultGeometryDirs();

/// The inputs of a coupled trial: its manifest (trial.json: arm model, robot, handle,
/// placement, markers) and msk-trial's output folder (ik.mot, so_activation.sto,
/// hand_load.xml, robot_joints). Throws msk::ParseError for a missing file.
ExportInputs InputsFromTrial(const std::string& manifest, const std::string& analysis_dir);

struct ExportReport {
  int frames = 0;
  double duration = 0;  ///< s
  int nodes = 0, tracks = 0;
  SceneNotes notes;
  GlbSummary glb;
};

/// Reads the inputs and builds the scene; throws msk::ParseError naming the file for bad input.
Scene BuildTrialScene(const ExportInputs& inputs, SceneNotes& notes);

/// BuildTrialScene then WriteGlb (atomic: no file on failure).
ExportReport ExportTrial(const ExportInputs& inputs, const std::string& output);

}  // namespace view
