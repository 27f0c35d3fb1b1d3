// Files → scene (trial_export.hpp). Every series is linearly interpolated onto the scene's
// times (msk::Table::ValueAt), so that a 125 Hz motion, 100 Hz robot log and any other rate
// line up; the scene's clock starts at the motion's first time (kept in the scene's extras).
#include "view/trial_export.hpp"

#include <stdexcept>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "msk/core/error.hpp"
#include "msk/io/coordinate_table.hpp"
#include "msk/io/external_loads_file.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/io/storage_file.hpp"
#include "msk/io/trc_file.hpp"
#include "msk/model/kinematics.hpp"
#include "phri/io/handle_file.hpp"
#include "trial/manifest.hpp"
#include "trial/placement.hpp"

namespace view {
namespace {
namespace fs = std::filesystem;

std::string Require(const std::string& path, const std::string& what) {
  if (!fs::is_regular_file(path)) throw msk::ParseError(path, what + " not found");
  return path;
}

// A muscle's column in an activation table: its name, or OpenSim 4's "/forceset/NAME/activation".
int MuscleColumn(const msk::Table& t, const std::string& muscle) {
  for (const std::string& label : {muscle, "/forceset/" + muscle + "/activation", muscle + "/activation"})
    if (const int c = t.FindColumn(label); c >= 0) return c;
  return -1;
}

}  // namespace

std::vector<std::string> DefaultGeometryDirs() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("MSK_GEOMETRY_PATH")) {
    std::string all = env;
    for (std::size_t a = 0; a <= all.size();) {
      const std::size_t b = std::min(all.find(':', a), all.size());
      if (b > a) dirs.push_back(all.substr(a, b - a));
      a = b + 1;
    }
  }
  for (const char* d : {VIEW_INSTALLED_GEOMETRY_DIR, VIEW_SOURCE_GEOMETRY_DIR})
    if (fs::is_directory(d)) dirs.emplace_back(d);
  return dirs;
}

ExportInputs InputsFromTrial(const std::string& manifest, const std::string& analysis_dir) {
  const trial::TrialManifest m = trial::ReadTrialManifest(manifest);
  if (m.arm_model.empty()) throw std::invalid_argument(manifest + ": the manifest names no arm model (\"models.arm\"): a robot-only recording");
  ExportInputs in;
  in.model = m.Path(m.arm_model);
  const fs::path a(analysis_dir);
  in.coordinates = Require((a / "ik.mot").string(), "msk-trial's inverse kinematics (ik.mot)");
  if (fs::is_regular_file(a / "StaticOptimization_activation.sto")) in.activations = (a / "StaticOptimization_activation.sto").string();
  if (fs::is_regular_file(a / "hand_load_ExternalLoads.xml")) in.external_loads = (a / "hand_load_ExternalLoads.xml").string();
  if (!m.markers.empty()) in.markers = m.Path(m.markers);
  if (!m.robot_model.empty()) {
    in.robot = m.Path(m.robot_model);
    in.robot_joints = m.Path(m.robot_joints);
    in.robot_in_ground = m.robot_in_ground;
    in.tip_link = m.tip_link;
    if (!m.handle.empty()) in.handle = m.Path(m.handle);
  }
  return in;
}

Scene BuildTrialScene(const ExportInputs& in, SceneNotes& notes) {
  const msk::Model model = msk::ReadOsim(Require(in.model, "model"));
  const msk::Table motion = msk::ReadStorage(Require(in.coordinates, "coordinates"));
  if (motion.num_frames() < 1) throw msk::ParseError(in.coordinates, "the motion has no frames");
  Scene scene;
  const double t0 = motion.time[0], t1 = motion.time[motion.num_frames() - 1];
  if (in.rate > 0) {
    const int n = static_cast<int>(std::floor((t1 - t0) * in.rate + 1e-9)) + 1;
    for (int k = 0; k < n; ++k) scene.times.push_back(static_cast<double>(k) / in.rate);
  } else {
    for (int k = 0; k < motion.num_frames(); ++k) {
      const double t = motion.time[k] - t0;
      if (k > 0 && !(t > scene.times.back())) throw msk::ParseError(in.coordinates, "time does not increase at frame " + std::to_string(k + 1));
      scene.times.push_back(t);
    }
  }
  const std::size_t frames = scene.times.size();
  // The motion's columns at the scene's times, then q (radians, couplers applied).
  msk::Table at = motion;
  at.time.resize(static_cast<Eigen::Index>(frames));
  at.values.resize(static_cast<Eigen::Index>(frames), motion.num_columns());
  for (std::size_t f = 0; f < frames; ++f) {
    at.time[static_cast<Eigen::Index>(f)] = t0 + scene.times[f];
    for (int c = 0; c < motion.num_columns(); ++c) at.values(static_cast<Eigen::Index>(f), c) = motion.ValueAt(c, t0 + scene.times[f]);
  }
  ArmMotion arm;
  arm.model = &model;
  arm.osim_path = in.model;
  arm.geometry_dirs = in.geometry_dirs;
  for (const std::string& d : DefaultGeometryDirs()) arm.geometry_dirs.push_back(d);
  arm.q = msk::CoordinatesFromTable(model, at).transpose();
  if (!in.activations.empty()) {
    const msk::Table act = msk::ReadStorage(Require(in.activations, "activations"));
    arm.activation = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(frames), static_cast<Eigen::Index>(model.muscles.size()), std::nan(""));
    int found = 0;
    for (std::size_t m = 0; m < model.muscles.size(); ++m) {
      const int c = MuscleColumn(act, model.muscles[m].name);
      if (c < 0) continue;
      ++found;
      for (std::size_t f = 0; f < frames; ++f) arm.activation(static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(m)) = act.ValueAt(c, t0 + scene.times[f]);
    }
    if (found == 0) throw msk::ParseError(in.activations, "no column names a muscle of the model (expected e.g. '" +
                                                              (model.muscles.empty() ? std::string("NAME") : model.muscles[0].name) + "')");
    if (found < static_cast<int>(model.muscles.size()))
      notes.lines.push_back(in.activations + ": " + std::to_string(model.muscles.size() - static_cast<std::size_t>(found)) + " of " +
                            std::to_string(model.muscles.size()) + " muscles have no activation column (drawn at rest colour)");
  }
  AddArm(scene, arm, in.scene, notes);
  if (!in.markers.empty()) {
    msk::MarkerTable trc = msk::ReadTrc(Require(in.markers, "markers"));
    trc.ConvertUnits(msk::LengthUnit::kMetre);
    std::vector<Eigen::Matrix3Xd> p(frames, Eigen::Matrix3Xd(3, trc.num_markers()));
    Eigen::Index k = 0;  // the scene's times increase: the frame before t only moves forward
    for (std::size_t f = 0; f < frames; ++f) {
      const double t = t0 + scene.times[f];
      // Linear interpolation between the two frames around t; a marker missing in either is missing.
      while (k + 1 < trc.time.size() && trc.time[k + 1] <= t) ++k;
      const Eigen::Index k1 = std::min<Eigen::Index>(k + 1, trc.time.size() - 1);
      const double w = k1 == k || t <= trc.time[k] ? 0.0 : std::min(1.0, (t - trc.time[k]) / (trc.time[k1] - trc.time[k]));
      for (int m = 0; m < trc.num_markers(); ++m)
        p[f].col(m) = (1 - w) * trc.position(static_cast<int>(k), m) + w * trc.position(static_cast<int>(k1), m);
    }
    AddMarkers(scene, trc.marker_names, p, in.scene);
  }
  if (!in.external_loads.empty()) {
    const msk::ExternalLoads spec = msk::ReadExternalLoads(Require(in.external_loads, "external loads"));
    const msk::ExternalLoadSet loads = msk::ReadExternalLoadSet(model, in.external_loads);
    std::vector<std::string> names;
    for (const auto& f : spec.forces) names.push_back(f.name);
    std::vector<Eigen::Matrix3Xd> F(frames), P(frames);
    msk::KinematicsWorkspace ws(model);
    std::vector<msk::AppliedLoad> applied;
    for (std::size_t f = 0; f < frames; ++f) {
      msk::CalcBodyPoses(model, ws, arm.q.row(static_cast<Eigen::Index>(f)).transpose());
      loads.At(t0 + scene.times[f], ws, applied);
      F[f].setConstant(3, static_cast<Eigen::Index>(names.size()), std::nan(""));
      P[f] = F[f];
      for (std::size_t k = 0; k < applied.size() && k < names.size(); ++k) {
        F[f].col(static_cast<Eigen::Index>(k)) = applied[k].force;
        P[f].col(static_cast<Eigen::Index>(k)) = applied[k].point;
      }
    }
    AddLoads(scene, names, F, P, in.scene);
  }
  RobotVisualModel robot;
  if (!in.robot.empty()) {
    robot = ReadRobotVisuals(Require(in.robot, "robot"));
    RobotMotion rm;
    rm.robot = &robot;
    const auto& g = in.robot_in_ground;
    rm.X_GW = trial::PlacementFromXyzRpy(g[0], g[1], g[2], g[3], g[4], g[5]);
    rm.joints = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(frames), 0);
    if (!in.robot_joints.empty()) {
      const msk::Table joints = msk::ReadStorage(Require(in.robot_joints, "robot joints"));
      for (int c = 0; c < joints.num_columns(); ++c) {
        bool known = false;
        for (const RobotLink& L : robot.links) known = known || (L.joint == joints.labels[static_cast<std::size_t>(c)] && L.joint_type != 0);
        if (!known) continue;
        rm.joint_names.push_back(joints.labels[static_cast<std::size_t>(c)]);
        rm.joints.conservativeResize(Eigen::NoChange, rm.joints.cols() + 1);
        for (std::size_t f = 0; f < frames; ++f) rm.joints(static_cast<Eigen::Index>(f), rm.joints.cols() - 1) = joints.ValueAt(c, t0 + scene.times[f]);
      }
      if (rm.joint_names.empty()) throw msk::ParseError(in.robot_joints, "no column names a movable joint of " + in.robot);
    }
    if (!in.handle.empty()) {
      const phri::HandleDescription h = phri::ReadHandle(Require(in.handle, "handle"));
      rm.has_handle = true;
      rm.tip_link = in.tip_link;
      rm.X_ES = h.X_ES;
      rm.grip_point = h.grip_point;
    }
    AddRobot(scene, rm, notes);
  }
  nlohmann::json extras = {{"model", in.model}, {"coordinates", in.coordinates}, {"time_offset", t0}};
  if (!in.activations.empty()) extras["activations"] = in.activations;
  if (!in.robot.empty()) extras["robot"] = in.robot;
  scene.extras_json = extras.dump();
  return scene;
}

ExportReport ExportTrial(const ExportInputs& inputs, const std::string& output) {
  ExportReport r;
  const Scene scene = BuildTrialScene(inputs, r.notes);
  r.frames = static_cast<int>(scene.times.size());
  r.duration = scene.times.empty() ? 0 : scene.times.back();
  r.nodes = static_cast<int>(scene.nodes.size());
  r.tracks = static_cast<int>(scene.tracks.size());
  r.glb = WriteGlb(scene, output);
  return r;
}

}  // namespace view
