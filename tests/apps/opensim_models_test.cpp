// OpenSim's own example models and trials (tests/reference/opensim-models/, the opensim-models
// collection with OpenSim 4.6's results): the gait10dof18musc walk through the command-line
// tools with OpenSim's own setup files, and Rajagopal 2016's kinematics and muscle paths.

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "msk/io/csv_file.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/io/storage_file.hpp"
#include "msk/io/trc_file.hpp"
#include "support/paths.hpp"
#include "support/run_tool.hpp"
#include "support/worst.hpp"

namespace {

const std::string kGait = "reference/opensim-models/gait10dof18musc";
const std::string kRaj = "reference/opensim-models/rajagopal2016";

// The largest difference of a column of `theirs` from ours (by label), relative to its range
// (or to 1 where the range is smaller), over every column of theirs.
double WorstOfRange(const msk::Table& ours, const msk::Table& theirs) {
  double worst = 0;
  for (int c = 0; c < theirs.num_columns(); ++c) {
    const Eigen::VectorXd o = theirs.values.col(c);
    const double range = o.maxCoeff() - o.minCoeff();
    worst = test::Worst(worst, (ours.values.col(ours.GetColumn(theirs.labels[static_cast<size_t>(c)])) - o).cwiseAbs().maxCoeff() / std::max(range, 1.0));
  }
  return worst;
}

}  // namespace

TEST_CASE("opensim-models: gait10dof18musc IK with OpenSim's setup agrees with OpenSim 4.6 within 0.1 deg, in degrees") {
  const std::string dir = test::ScratchDir("osm_gait_ik");
  const std::string g = test::ReferencePath(kGait);
  // The setup names its model and markers relative to itself (../subject01.osim).
  const auto r = test::RunTool("msk-ik", "--setup " + g + "/IK/walk_Setup_IK.xml -o " + dir + "/ik.mot");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::Table ours = msk::ReadStorage(dir + "/ik.mot"), ref = msk::ReadStorage(g + "/osim46/subject01_walk_IK.mot");
  CHECK(ours.in_degrees);
  REQUIRE(ours.num_frames() == ref.num_frames());
  CHECK((ours.time - ref.time).cwiseAbs().maxCoeff() < 1e-9);
  const msk::Model model = msk::ReadOsim(g + "/subject01.osim");
  for (const auto& q : model.coordinates) {
    const double d = (ours.values.col(ours.GetColumn(q.name)) - ref.values.col(ref.GetColumn(q.name))).cwiseAbs().maxCoeff();
    INFO(q.name << ": worst " << d << (q.motion_type == msk::MotionType::kRotational ? " deg" : " m"));
    // Rotational in degrees (the knee too: a rotation whose translations are splines of it).
    if (q.motion_type == msk::MotionType::kRotational) CHECK(test::Worst(0, d) <= 0.1);
    else CHECK(test::Worst(0, d) <= 1e-4);  // pelvis translations, m
  }
}

TEST_CASE("opensim-models: gait10dof18musc ID with OpenSim's setup on OpenSim's IK gives OpenSim's 157 resampled frames") {
  const std::string dir = test::ScratchDir("osm_gait_id");
  const std::string g = test::ReferencePath(kGait);
  // The IK file prints 60 Hz times to the millisecond (steps of 0.016 and 0.017 s): OpenSim
  // resamples at 0.016 s before its 6 Hz filter, and so must we.
  const auto r = test::RunTool("msk-id", "--setup " + g + "/ID/walk_Setup_ID.xml --coordinates " + g + "/osim46/subject01_walk_IK.mot -o " + dir +
                                             "/id.sto");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::Table ours = msk::ReadStorage(dir + "/id.sto"), ref = msk::ReadStorage(g + "/osim46/subject01_walk_ID.sto");
  REQUIRE(ours.num_frames() == ref.num_frames());
  CHECK((ours.time - ref.time).cwiseAbs().maxCoeff() < 1e-9);
  REQUIRE(ours.labels.size() == ref.labels.size());
  for (const std::string& c : ref.labels) {
    REQUIRE(ours.FindColumn(c) >= 0);  // knee_angle_r_moment: the knee is Rotational
    const Eigen::VectorXd d = ours.values.col(ours.GetColumn(c)) - ref.values.col(ref.GetColumn(c));
    const Eigen::VectorXd y = ref.values.col(ref.GetColumn(c));
    const double rms_pct = 100 * std::sqrt(d.squaredNorm() / static_cast<double>(d.size())) / (y.maxCoeff() - y.minCoeff());
    INFO(c << ": RMS " << rms_pct << " % of range, worst " << d.cwiseAbs().maxCoeff());
    CHECK(test::Worst(0, rms_pct) < 1.0);                       // the acceptance
    CHECK(test::Worst(0, d.cwiseAbs().maxCoeff()) < 1e-6);  // what we reach: OpenSim's printed digits
  }
}

TEST_CASE("opensim-models: Rajagopal 2016 markers, muscle lengths and moment arms agree with OpenSim 4.6") {
  const std::string dir = test::ScratchDir("osm_rajagopal");
  const std::string m = test::ReferencePath(kRaj + "/Rajagopal2016.osim"), poses = test::ReferencePath(kRaj + "/poses_seed7/poses.mot");
  auto r = test::RunTool("msk-fk", "--model " + m + " --coordinates " + poses + " --units m -o " + dir + "/markers.trc");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::MarkerTable fk = msk::ReadTrc(dir + "/markers.trc");
  const msk::CsvTable mk = msk::ReadCsv(test::ReferencePath(kRaj + "/poses_seed7/markers.csv"), msk::CsvMissing::kAllowed);
  REQUIRE(fk.num_frames() == mk.values.rows());
  double worst_marker = 0;
  for (int i = 0; i < fk.num_markers(); ++i)
    for (int a = 0; a < 3; ++a) {
      const int c = mk.GetColumn(fk.marker_names[static_cast<size_t>(i)] + "_" + "xyz"[a]);
      worst_marker = test::Worst(worst_marker, (fk.positions.col(3 * i + a) - mk.values.col(c)).cwiseAbs().maxCoeff());
    }
  INFO("markers: worst " << worst_marker << " m over " << fk.num_markers() << " markers");
  CHECK(worst_marker < 1e-5);

  r = test::RunTool("msk-ma", "--model " + m + " --coordinates " + poses + " -o " + dir + "/ma");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::Table len = msk::ReadStorage(dir + "/ma/Rajagopal2016_MuscleAnalysis_Length.sto");
  const msk::CsvTable lref = msk::ReadCsv(test::ReferencePath(kRaj + "/poses_seed7/lengths.csv"), msk::CsvMissing::kAllowed);
  double worst_length = 0;
  for (size_t c = 1; c < lref.labels.size(); ++c)
    worst_length = test::Worst(worst_length, (len.values.col(len.GetColumn(lref.labels[c])) - lref.values.col(static_cast<int>(c))).cwiseAbs().maxCoeff());
  INFO("lengths: worst " << worst_length << " m over " << lref.labels.size() - 1 << " muscles");
  CHECK(worst_length < 5e-4);
  CHECK(worst_length < 1e-9);  // no ellipsoid or torus here: the same cylinders, to rounding

  // moment_arms.csv: pose, muscle, coordinate, fdma (−dL/dq, central difference h = 1e-6).
  const std::string text = test::ReadText(test::ReferencePath(kRaj + "/poses_seed7/moment_arms.csv"));
  std::map<std::string, msk::Table> by_coord;
  double worst_arm = 0;
  int rows = 0;
  size_t at = text.find('\n') + 1;
  while (at < text.size()) {
    const size_t end = text.find('\n', at);
    const std::string line = text.substr(at, end - at);
    at = end == std::string::npos ? text.size() : end + 1;
    if (line.empty()) continue;
    const size_t c1 = line.find(','), c2 = line.find(',', c1 + 1), c3 = line.find(',', c2 + 1);
    const int pose = std::stoi(line.substr(0, c1));
    const std::string muscle = line.substr(c1 + 1, c2 - c1 - 1), coord = line.substr(c2 + 1, c3 - c2 - 1);
    const double fdma = std::stod(line.substr(c3 + 1));
    auto it = by_coord.find(coord);
    if (it == by_coord.end()) it = by_coord.emplace(coord, msk::ReadStorage(dir + "/ma/Rajagopal2016_MuscleAnalysis_MomentArm_" + coord + ".sto")).first;
    worst_arm = test::Worst(worst_arm, std::abs(it->second.values(pose, it->second.GetColumn(muscle)) - fdma));
    ++rows;
  }
  INFO("moment arms: worst " << worst_arm << " m over " << rows << " (pose, muscle, coordinate)");
  CHECK(rows == 30 * 80 * 29);
  CHECK(worst_arm < 1e-3);
  CHECK(worst_arm < 1e-8);
}

TEST_CASE("opensim-models: gait10dof18musc SO with the reserve set agrees with OpenSim 4.6 within 0.03 activation at every frame") {
  const std::string dir = test::ScratchDir("osm_gait_so");
  const std::string g = test::ReferencePath(kGait);
  const msk::Table ref = msk::ReadStorage(g + "/osim46/walk_StaticOptimization_activation.sto");
  auto check = [&](const std::string& out) {
    const msk::Table ours = msk::ReadStorage(out + "/walk_StaticOptimization_activation.sto");
    const msk::Table status = msk::ReadStorage(out + "/walk_StaticOptimization_status.sto");
    REQUIRE(ours.num_frames() == ref.num_frames());  // 0.59 to 1.598 s on the resampled grid
    CHECK((ours.time - ref.time).cwiseAbs().maxCoeff() < 1e-9);
    CHECK(status.values.col(status.GetColumn("converged")).minCoeff() == 1);
    double worst_muscle = 0, worst_residual = 0;
    for (const std::string& c : ref.labels) {
      REQUIRE(ours.FindColumn(c) >= 0);
      const double d = (ours.values.col(ours.GetColumn(c)) - ref.values.col(ref.GetColumn(c))).cwiseAbs().maxCoeff();
      // Muscles and coordinate reserves are activations; FX, FY, MZ are controls of 1–2 N
      // (N·m) actuators, tens in size: compare those relative to OpenSim's range.
      const bool residual = c == "FX" || c == "FY" || c == "MZ" || c == "lumbar_extension_reserve";
      if (residual) {
        const Eigen::VectorXd y = ref.values.col(ref.GetColumn(c));
        worst_residual = test::Worst(worst_residual, d / (y.maxCoeff() - y.minCoeff()));
      } else {
        worst_muscle = test::Worst(worst_muscle, d);
      }
    }
    INFO("activations: worst " << worst_muscle << "; residual actuators: worst " << worst_residual << " of their range");
    CHECK(worst_muscle < 0.03);
    CHECK(worst_muscle < 0.01);  // measured 0.0048: OpenSim's optimizer stops at its 1e-4 criterion
    CHECK(worst_residual < 1e-4);
  };
  // OpenSim's own AnalyzeTool setup: the model with the reserve set already appended.
  auto r = test::RunTool("msk-so", "--setup " + g + "/osim46/walk_Setup_SO.xml -o " + dir + "/a");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  check(dir + "/a");
  // The generic model plus the reserve file, as an AnalyzeTool setup appends it
  // (replace_force_set false, force_set_files).
  std::string setup = test::ReadText(g + "/osim46/walk_Setup_SO.xml");
  auto swap = [&](const std::string& from, const std::string& to) {
    const size_t at = setup.find(from);
    REQUIRE(at != std::string::npos);
    setup.replace(at, from.size(), to);
  };
  swap("<model_file>./subject01_with_reserves.osim</model_file>", "<model_file>" + g + "/subject01.osim</model_file>");
  swap("<force_set_files />", "<force_set_files>" + g + "/gait10dof_Reserve_Actuators.xml</force_set_files>");
  swap("<coordinates_file>./subject01_walk_IK.mot</coordinates_file>", "<coordinates_file>" + g + "/osim46/subject01_walk_IK.mot</coordinates_file>");
  swap("<external_loads_file>../ExperimentalData/subject01_walk_grf.xml</external_loads_file>",
       "<external_loads_file>" + g + "/ExperimentalData/subject01_walk_grf.xml</external_loads_file>");
  test::WriteText(dir + "/setup.xml", setup);
  r = test::RunTool("msk-so", "--setup " + dir + "/setup.xml -o " + dir + "/b");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  check(dir + "/b");
}

TEST_CASE("opensim-models: Rajagopal walking IK on OpenSim's scaled model fits every frame at least as well as OpenSim 4.6") {
  // The pipeline's own IK setup on OpenSim's placed model (osim46/subject_scaled_walk.osim).
  // OpenSim's assembler stops at its accuracy; our solves go on to the minimum, so the marker
  // error is lower frame by frame, while the joint angles differ where the fit barely depends
  // on them (pro_sup, docs/scaling.md).
  const std::string dir = test::ScratchDir("osm_rajagopal_ik");
  const std::string p = test::ReferencePath(kRaj + "/pipeline_walk");
  const auto r = test::RunTool("msk-ik", "--setup " + p + "/IK/ik_setup_walk.xml --model " + p + "/osim46/subject_scaled_walk.osim -o " + dir + "/ik.mot");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::Table ours = msk::ReadStorage(dir + "/ik_ik_marker_errors.sto"), theirs = msk::ReadStorage(p + "/osim46/walk_ik_marker_errors.sto");
  REQUIRE(ours.num_frames() == theirs.num_frames());
  const Eigen::VectorXd e = ours.values.col(ours.GetColumn("total_squared_error")), o = theirs.values.col(theirs.GetColumn("total_squared_error"));
  INFO("mean total squared error: ours " << e.mean() << " m^2, OpenSim " << o.mean() << " m^2; worst excess " << (e - o).maxCoeff());
  CHECK((e - o).maxCoeff() <= 1e-7);  // OpenSim prints 8 decimals
  CHECK(e.mean() < o.mean());
  CHECK(ours.values.col(ours.GetColumn("status")).cwiseAbs().maxCoeff() == 0);
  // The well-determined coordinates agree closely: the legs and pelvis.
  const msk::Table q = msk::ReadStorage(dir + "/ik.mot"), qo = msk::ReadStorage(p + "/osim46/ik_output_walk.mot");
  double worst = 0;
  for (const char* c : {"pelvis_tilt", "pelvis_list", "pelvis_rotation", "hip_flexion_r", "hip_adduction_r", "hip_flexion_l", "ankle_angle_r", "ankle_angle_l"})
    worst = test::Worst(worst, (q.values.col(q.GetColumn(c)) - qo.values.col(qo.GetColumn(c))).cwiseAbs().maxCoeff());
  INFO("worst leg/pelvis difference " << worst << " deg");
  CHECK(worst < 2.0);
}

TEST_CASE("opensim-models: inverse dynamics on our msk-scale model of the Rajagopal walk equals OpenSim 4.6's on its own") {
  // OpenSim's ID ran on its placed model; placement moves only markers, so the dynamics are
  // those of the scaled model, which msk-scale makes from the same setup.
  const std::string dir = test::ScratchDir("osm_rajagopal_id");
  const std::string p = test::ReferencePath(kRaj + "/pipeline_walk");
  auto r = test::RunTool("msk-scale", "--setup " + p + "/Scale/scale_setup_walk_scaleOnly.xml --results-dir " + dir + " --scaled-model " + dir +
                                          "/scaled.osim -o " + dir + "/placed.osim");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  r = test::RunTool("msk-id", "--setup " + p + "/ID/id_setup_walk.xml --model " + dir + "/scaled.osim --coordinates " + p +
                                  "/osim46/ik_output_walk.mot --lowpass 6 -o " + dir + "/id.sto");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::Table ours = msk::ReadStorage(dir + "/id.sto"), theirs = msk::ReadStorage(p + "/osim46/id_output_walk.sto");
  REQUIRE(ours.num_frames() == theirs.num_frames());
  const double worst = WorstOfRange(ours, theirs);
  INFO("worst difference " << worst << " of the range");
  CHECK(worst < 1e-6);
}

TEST_CASE("opensim-models: Rajagopal scale, marker placement, IK and ID in sequence agree with OpenSim 4.6 run to convergence") {
  // OpenSim's own outputs of these steps (osim46/) are where its assembler stops at accuracy
  // 1e-4 (placement) and 1e-5 (IK), and that stopping point moves by millimetres when the trial
  // moves by a tenth of its printed digit (opensim-converged/rajagopal_walk/placement_sensitivity.csv).
  // Run with the assembler converged (accuracy 1e-10, make_rajagopal_converged.py), OpenSim has
  // one answer, and ours is it: the pipeline as a user runs it, each step on the last one's output.
  const std::string dir = test::ScratchDir("osm_rajagopal_chain");
  const std::string p = test::ReferencePath(kRaj + "/pipeline_walk");
  const std::string c = test::ReferencePath("reference/opensim-converged/rajagopal_walk");
  auto r = test::RunTool("msk-scale", "--setup " + p + "/Scale/scale_setup_walk_scaleOnly.xml --results-dir " + dir + "/scale --scaled-model " + dir +
                                          "/scaled.osim -o " + dir + "/scale/placed.osim");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::string setup = test::ReadText(p + "/Scale/scale_setup_walk.xml");
  auto swap = [&](const std::string& from, const std::string& to) {
    const size_t at = setup.find(from);
    REQUIRE(at != std::string::npos);
    setup.replace(at, from.size(), to);
  };
  swap("<model_file>subject_scaled_walk.osim</model_file>", "<model_file>" + dir + "/scaled.osim</model_file>");
  swap("<marker_file>../ExpData/static_walk_2.trc</marker_file>", "<marker_file>" + p + "/ExpData/static_walk_2.trc</marker_file>");
  test::WriteText(dir + "/place.xml", setup);
  r = test::RunTool("msk-scale", "--setup " + dir + "/place.xml --results-dir " + dir + "/place -o " + dir + "/placed.osim");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);

  // Placed markers: OpenSim's converged marker set read onto our model replaces each by name.
  const msk::Model ours = msk::ReadOsim(dir + "/placed.osim");
  msk::Model theirs = ours;
  msk::UpdateMarkerSet(theirs, c + "/placement_markerset.xml");
  std::vector<double> moved;
  for (const msk::Marker& m : ours.markers) {
    if (m.fixed) continue;
    const int k = theirs.FindMarker(m.name);
    REQUIRE(k >= 0);
    moved.push_back((m.location - theirs.markers[static_cast<size_t>(k)].location).norm());
  }
  REQUIRE(moved.size() == 28);
  std::sort(moved.begin(), moved.end());
  WARN("placed markers against OpenSim converged: median " << moved[moved.size() / 2] * 1e3 << " mm, worst " << moved.back() * 1e3 << " mm");
  CHECK(moved.back() < 1e-3);   // the bound; measured 0.063 mm (L.Forearm)
  CHECK(moved.back() < 3e-4);
  CHECK(moved[moved.size() / 2] < 1e-6);  // measured 4.7e-8 m

  // IK with the pipeline's setup on our placed model, against OpenSim's on its placed model.
  r = test::RunTool("msk-ik", "--setup " + p + "/IK/ik_setup_walk.xml --model " + dir + "/placed.osim -o " + dir + "/ik.mot");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::Table q = msk::ReadStorage(dir + "/ik.mot"), qo = msk::ReadStorage(c + "/ik_walk.mot");
  REQUIRE(q.num_frames() == qo.num_frames());
  double worst_angle = 0, worst_translation = 0;
  for (const msk::Coordinate& k : ours.coordinates) {
    const int a = q.FindColumn(k.name), b = qo.FindColumn(k.name);
    if (b < 0) continue;
    REQUIRE(a >= 0);
    const double d = (q.values.col(a) - qo.values.col(b)).cwiseAbs().maxCoeff();  // degrees or m, as both files print
    if (k.motion_type == msk::MotionType::kTranslational) worst_translation = test::Worst(worst_translation, d);
    else worst_angle = test::Worst(worst_angle, d);
  }
  WARN("IK against OpenSim converged over 238 frames: worst angle " << worst_angle << " deg, worst translation " << worst_translation << " m");
  CHECK(worst_angle < 0.05);         // measured 0.0051 deg (elbow_flex_l); OpenSim's own 1e-5 stop is 61 deg off it (pro_sup)
  CHECK(worst_translation < 1e-5);   // measured under 1e-6 m

  // ID with the pipeline's setup on our IK, against OpenSim's on its converged IK.
  r = test::RunTool("msk-id", "--setup " + p + "/ID/id_setup_walk.xml --model " + dir + "/placed.osim --coordinates " + dir + "/ik.mot --lowpass 6 -o " +
                                  dir + "/id.sto");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::Table f = msk::ReadStorage(dir + "/id.sto"), fo = msk::ReadStorage(c + "/id_walk.sto");
  REQUIRE(f.num_frames() == fo.num_frames());
  const double worst = WorstOfRange(f, fo);
  WARN("ID against OpenSim converged: worst " << worst << " of the range");
  CHECK(worst < 1e-3);  // the 0.1 %
  CHECK(worst < 5e-4);  // measured 1.8e-4
}
