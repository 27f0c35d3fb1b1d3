#include "view/trial_scene.hpp"

#include <catch2/catch.hpp>
#include <map>
#include <random>

#include "msk/io/coordinate_table.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/io/storage_file.hpp"
#include "msk/path/geometry_path.hpp"
#include "msk/path/moment_arm.hpp"
#include "msk/scale/model_scaling.hpp"
#include "phri/io/urdf_file.hpp"
#include "phri/robot/kinematics.hpp"
#include "support/paths.hpp"
#include "view/trial_export.hpp"

namespace {

// The end of a unit +y segment node at frame f: T + R·(0, s_y, 0).
Eigen::Vector3d SegmentEnd(const view::Scene& s, int node, std::size_t f, Eigen::Vector3d* start = nullptr) {
  Eigen::Vector3d t = Eigen::Vector3d::Zero(), sc = Eigen::Vector3d::Ones();
  Eigen::Quaterniond r = Eigen::Quaterniond::Identity();
  for (const view::Track& tr : s.tracks) {
    if (tr.node != node) continue;
    const float* v = tr.values.data() + f * (tr.path == view::TrackPath::kRotation ? 4 : 3);
    if (tr.path == view::TrackPath::kTranslation) t = {v[0], v[1], v[2]};
    if (tr.path == view::TrackPath::kScale) sc = {v[0], v[1], v[2]};
    if (tr.path == view::TrackPath::kRotation) r = Eigen::Quaterniond(v[3], v[0], v[1], v[2]);
  }
  if (start) *start = t;
  return t + r.normalized() * Eigen::Vector3d(0, sc.y(), 0);
}

int Node(const view::Scene& s, const std::string& name) {
  for (std::size_t i = 0; i < s.nodes.size(); ++i)
    if (s.nodes[i].name == name) return static_cast<int>(i);
  return -1;
}

view::Scene Arm26Scene(view::SceneNotes& notes) {
  view::ExportInputs in;
  in.model = test::ReferencePath("models/arm26/arm26.osim");
  in.coordinates = test::ReferencePath("data/arm26_tutorial/InverseKinematics/arm26_InverseKinematics.mot");
  return view::BuildTrialScene(in, notes);
}

}  // namespace

TEST_CASE("view: each muscle is a continuous chain from origin to insertion as long as its wrapped path") {
  view::SceneNotes notes;
  const view::Scene scene = Arm26Scene(notes);
  const msk::Model model = msk::ReadOsim(test::ReferencePath("models/arm26/arm26.osim"));
  CHECK(notes.meshes_missing == 0);
  CHECK(notes.meshes_drawn == static_cast<int>(model.geometry.size()));
  const msk::Table motion = msk::ReadStorage(test::ReferencePath("data/arm26_tutorial/InverseKinematics/arm26_InverseKinematics.mot"));
  const Eigen::MatrixXd q = msk::CoordinatesFromTable(model, motion);
  REQUIRE(scene.times.size() == static_cast<std::size_t>(motion.num_frames()));
  msk::PathWorkspace ws(model);
  double worst_gap = 0, worst_length = 0;
  for (std::size_t f : {std::size_t(0), scene.times.size() / 2, scene.times.size() - 1}) {
    msk::CalcBodyPoses(model, ws.kinematics, q.col(static_cast<Eigen::Index>(f)));
    for (const msk::Muscle& m : model.muscles) {
      const double length = msk::CalcPathLength(model, m.path, ws.kinematics, q.col(static_cast<Eigen::Index>(f)), ws.path, ws.convention);
      double drawn = 0;
      Eigen::Vector3d previous_end = ws.path.nodes.front().p_G, start;
      for (int k = 0;; ++k) {
        const int node = Node(scene, "muscle:" + m.name + "/" + std::to_string(k));
        if (node < 0) break;
        const Eigen::Vector3d end = SegmentEnd(scene, node, f, &start);
        if ((end - start).norm() == 0) continue;  // a segment this frame's path does not use
        worst_gap = std::max(worst_gap, (start - previous_end).norm());
        drawn += (end - start).norm();
        previous_end = end;
      }
      worst_gap = std::max(worst_gap, (previous_end - ws.path.nodes.back().p_G).norm());
      worst_length = std::max(worst_length, std::abs(drawn - length) / length);
    }
  }
  CHECK(worst_gap < 1e-6);       // float32 keys: a few µm would show; we are far below
  CHECK(worst_length < 0.003);   // the arcs' chords fall short of the surface by under 0.3 %
}

TEST_CASE("view: the points drawn over a wrap cylinder lie on it") {
  // arm26's TRIlong wraps over TRI, a cylinder on the humerus; at full flexion the path is on it.
  const msk::Model model = msk::ReadOsim(test::ReferencePath("models/arm26/arm26.osim"));
  int w = -1;
  for (std::size_t i = 0; i < model.wrap_objects.size(); ++i)
    if (model.wrap_objects[i].shape == msk::WrapShape::kCylinder) w = static_cast<int>(i);
  REQUIRE(w >= 0);
  const msk::WrapObject& cyl = model.wrap_objects[static_cast<std::size_t>(w)];
  view::Scene scene;
  scene.times = {0.0};
  view::ArmMotion arm;
  arm.model = &model;
  arm.osim_path = test::ReferencePath("models/arm26/arm26.osim");
  Eigen::VectorXd q0 = model.DefaultCoordinates();
  q0[model.GetCoordinate("r_elbow_flex")] = 2.2;
  arm.q = q0.transpose();
  view::SceneNotes notes;
  view::AddArm(scene, arm, view::SceneOptions{}, notes);
  msk::KinematicsWorkspace kin(model);
  msk::CalcBodyPoses(model, kin, q0);
  const msk::Transform X_GW = kin.X_GB[static_cast<std::size_t>(cyl.body)] * cyl.X_BW;
  int on_surface = 0;
  for (std::size_t n = 0; n < scene.nodes.size(); ++n) {
    if (scene.nodes[n].name.rfind("muscle:", 0) != 0 || scene.nodes[n].mesh < 0) continue;
    Eigen::Vector3d start;
    const Eigen::Vector3d end = SegmentEnd(scene, static_cast<int>(n), 0, &start);
    if ((end - start).norm() == 0) continue;
    const Eigen::Vector3d r = X_GW.inverse() * start;
    if (std::abs(r.head<2>().norm() - cyl.radius) < 1e-5) ++on_surface;
  }
  // Each wrapping muscle: its tangent point and the arc points after it.
  CHECK(on_surface >= view::SceneOptions{}.wrap_arc_points + 1);
}

TEST_CASE("view: the robot's links are where phri's kinematics puts them") {
  const std::string urdf = test::ReferencePath("models/sawyer/sawyer.urdf");
  const view::RobotVisualModel visuals = view::ReadRobotVisuals(urdf);
  const phri::RobotModel robot = phri::ReadUrdf(urdf, "base", "right_hand");
  phri::RobotWorkspace ws(robot);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  const int tip = visuals.FindLink("right_hand");
  REQUIRE(tip >= 0);
  REQUIRE(visuals.FindLink("base") == 0);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q(robot.num_joints());
    std::map<std::string, double> named;
    for (int j = 0; j < robot.num_joints(); ++j) named[robot.joints[static_cast<std::size_t>(j)].name] = q[j] = u(rng);
    phri::CalcRobotKinematics(robot, ws, q);
    std::vector<view::Transform> X_WL;
    view::CalcLinkPoses(visuals, named, X_WL);
    CHECK((X_WL[static_cast<std::size_t>(tip)].matrix() - ws.X_WE.matrix()).norm() < 1e-12);
  }
  // Every mesh the URDF names is in the repository (l4 under its .STL).
  int meshes = 0, found = 0;
  for (const view::RobotVisual& v : visuals.visuals) meshes += v.shape == view::VisualShape::kMesh, found += !v.mesh_path.empty();
  CHECK(meshes == 9);
  CHECK(found == meshes);
  CHECK(visuals.notes.size() == 1);
}

TEST_CASE("view: the model's geometry is read, written back and scaled with its bodies") {
  const msk::Model mobl = msk::ReadOsim(test::ReferencePath("models/mobl_arms/MOBL_ARMS_41.osim"));
  CHECK(mobl.geometry.size() == 33);
  const msk::Model raj = msk::ReadOsim(test::ReferencePath("reference/opensim-models/rajagopal2016/Rajagopal2016.osim"));
  CHECK(raj.geometry.size() == 81);
  const msk::Model back = msk::ParseOsim("written.osim", msk::FormatOsim(mobl));
  REQUIRE(back.geometry.size() == mobl.geometry.size());
  for (std::size_t i = 0; i < back.geometry.size(); ++i) {
    CHECK(back.geometry[i].mesh_file == mobl.geometry[i].mesh_file);
    CHECK(back.geometry[i].body == mobl.geometry[i].body);
    CHECK((back.geometry[i].scale - mobl.geometry[i].scale).norm() == 0);
    CHECK((back.geometry[i].X_BG.matrix() - mobl.geometry[i].X_BG.matrix()).norm() < 1e-15);
  }
  const msk::Model scaled = msk::ScaleModel(mobl, {{"humerus", Eigen::Vector3d(1.1, 1.2, 1.3)}}, {});
  const int humerus = mobl.GetBody("humerus");
  for (std::size_t i = 0; i < scaled.geometry.size(); ++i) {
    const Eigen::Vector3d want = mobl.geometry[i].body == humerus ? mobl.geometry[i].scale.cwiseProduct(Eigen::Vector3d(1.1, 1.2, 1.3)) : mobl.geometry[i].scale;
    CHECK((scaled.geometry[i].scale - want).norm() < 1e-15);
  }
}

TEST_CASE("view: OpenSim's walking models export with every bone") {
  SECTION("gait10dof18musc, its walk coloured by OpenSim's static optimization") {
    view::ExportInputs in;
    in.model = test::ReferencePath("reference/opensim-models/gait10dof18musc/subject01.osim");
    in.coordinates = test::ReferencePath("reference/opensim-models/gait10dof18musc/osim46/subject01_walk_IK.mot");
    in.activations = test::ReferencePath("reference/opensim-models/gait10dof18musc/osim46/walk_StaticOptimization_activation.sto");
    view::SceneNotes notes;
    const view::Scene s = view::BuildTrialScene(in, notes);
    CHECK(notes.meshes_missing == 0);
    CHECK(notes.meshes_drawn == 19);
    const msk::Table ik = msk::ReadStorage(in.coordinates);
    CHECK(s.times.size() == static_cast<std::size_t>(ik.num_frames()));
    CHECK(s.times.back() == Approx(ik.time[ik.num_frames() - 1] - ik.time[0]));
    int coloured = 0;
    for (const view::Material& m : s.materials) coloured += !m.activation.empty();
    CHECK(coloured == 18);
  }
  SECTION("gait10dof18musc: the experimental markers sit where OpenSim's IK errors put them") {
    const std::string dir = "reference/opensim-models/gait10dof18musc/";
    view::ExportInputs in;
    in.model = test::ReferencePath(dir + "subject01.osim");
    in.coordinates = test::ReferencePath(dir + "osim46/subject01_walk_IK.mot");
    in.markers = test::ReferencePath(dir + "ExperimentalData/subject01_walk.trc");
    view::SceneNotes notes;
    const view::Scene s = view::BuildTrialScene(in, notes);
    const msk::Model model = msk::ReadOsim(in.model);
    const Eigen::MatrixXd q = msk::CoordinatesFromTable(model, msk::ReadStorage(in.coordinates));
    const msk::Table errors = msk::ReadStorage(test::ReferencePath(dir + "osim46/subject01_walk_ik_marker_errors.sto"));
    REQUIRE(errors.num_frames() == static_cast<int>(s.times.size()));
    msk::KinematicsWorkspace ws(model);
    Eigen::Matrix3Xd p(3, model.markers.size());
    double worst = 0;
    for (std::size_t f = 0; f < s.times.size(); ++f) {
      msk::CalcBodyPoses(model, ws, q.col(static_cast<Eigen::Index>(f)));
      msk::CalcMarkerPositions(model, ws, p);
      double largest = 0;  // OpenSim's marker_error_max: the largest model-to-experimental distance
      for (std::size_t k = 0; k < model.markers.size(); ++k) {
        const int node = Node(s, "experimental:" + model.markers[k].name);
        if (node < 0) continue;
        Eigen::Vector3d at;
        SegmentEnd(s, node, f, &at);
        largest = std::max(largest, (at - p.col(static_cast<Eigen::Index>(k))).norm());
      }
      worst = std::max(worst, std::abs(largest - errors.values(static_cast<Eigen::Index>(f), errors.GetColumn("marker_error_max"))));
    }
    CHECK(worst < 2e-5);  // m: float32 positions of ~1 m and OpenSim's 8 printed digits
  }
  SECTION("Rajagopal 2016, scaled, walking") {
    view::ExportInputs in;
    in.model = test::ReferencePath("reference/opensim-models/rajagopal2016/pipeline_walk/osim46/subject_scaled_walk.osim");
    in.coordinates = test::ReferencePath("reference/opensim-models/rajagopal2016/pipeline_walk/osim46/ik_output_walk.mot");
    in.rate = 30;
    view::SceneNotes notes;
    const view::Scene s = view::BuildTrialScene(in, notes);
    CHECK(notes.meshes_missing == 0);
    CHECK(notes.meshes_drawn == 81);
    CHECK(s.times.size() > 10);
  }
}

TEST_CASE("view: a 2 s MoBL-ARMS trial at 100 Hz with the robot stays under 20 MB") {
  view::ExportInputs in;
  in.model = test::ReferencePath("models/mobl_arms/MOBL_ARMS_41.osim");
  in.coordinates = test::ReferencePath("reference/opensim-4.6/mobl/synthetic_motion.mot");
  in.markers = test::ReferencePath("reference/opensim-4.6/mobl/synthetic_markers.trc");
  in.robot = test::ReferencePath("models/sawyer/sawyer.urdf");
  in.handle = test::ReferencePath("models/sawyer/handle.json");
  const view::ExportReport r = view::ExportTrial(in, test::ScratchDir("view_size") + "/mobl.glb");
  CHECK(r.frames == 201);
  CHECK(r.duration == Approx(2.0));
  CHECK(r.glb.bytes < 20u * 1000 * 1000);
  CHECK(r.notes.meshes_missing == 30);  // MoBL-ARMS' thorax, shoulder and hand meshes are not in the collection
}
