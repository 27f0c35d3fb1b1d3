#include "msk/tool/muscle_analysis_tool.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "msk/core/error.hpp"
#include "msk/io/coordinate_table.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/io/storage_file.hpp"
#include "msk/muscle/force_law.hpp"
#include "msk/path/moment_arm.hpp"
#include "msk/path/opensim_moment_arm.hpp"

namespace msk {
namespace {

std::vector<int> SelectMuscles(const Model& model, const std::vector<std::string>& names) {
  std::vector<int> sel;
  if (names.empty())
    for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) sel.push_back(m);
  for (const auto& n : names) {
    const int m = model.FindMuscle(n);
    if (m < 0) throw std::invalid_argument("--muscles: the model has no muscle '" + n + "'");
    sel.push_back(m);
  }
  return sel;
}

constexpr const char* kStates[] = {"FiberLength", "NormalizedFiberLength", "PennationAngle", "TendonForce", "ActiveFiberForce", "PassiveFiberForce"};

}  // namespace

ToolRun RunMuscleAnalysisTool(MuscleAnalysisToolSettings s, const ToolCallbacks& cb) {
  const Model model = ReadOsim(s.model_file);
  const Table motion = ReadStorage(s.coordinates_file);
  Eigen::MatrixXd Q;
  try {
    Q = CoordinatesFromTable(model, motion);
  } catch (const std::invalid_argument& e) {
    throw ParseError(s.coordinates_file, e.what());
  }
  const std::vector<int> sel = SelectMuscles(model, s.muscles);
  std::vector<MuscleForceLaw> laws;
  if (s.activation)
    for (int m : sel) laws.emplace_back(model.muscles[static_cast<size_t>(m)]);
  std::vector<const PathDescription*> paths;
  std::vector<std::string> labels;
  for (int m : sel) {
    paths.push_back(&model.muscles[static_cast<size_t>(m)].path);
    labels.push_back(model.muscles[static_cast<size_t>(m)].name);
  }
  const std::vector<int> coords = model.IndependentCoordinates();
  const int frames = motion.num_frames(), nm = static_cast<int>(sel.size()), nc = static_cast<int>(coords.size());
  Eigen::MatrixXd lengths(frames, nm);
  std::vector<Eigen::MatrixXd> arms(static_cast<size_t>(nc), Eigen::MatrixXd(frames, nm));
  std::vector<Eigen::MatrixXd> states;
  if (s.activation) states.assign(6, Eigen::MatrixXd(frames, nm));
  PathWorkspace ws(model, ParsePathConvention(s.paths));
  Eigen::VectorXd L(nm);
  Eigen::MatrixXd R(nm, nc);
  const auto start = std::chrono::steady_clock::now();
  for (int f = 0; f < frames; ++f) {
    if (s.opensim_moment_arms) {
      CalcOpenSimAppliedMomentArms(model, paths, Q.col(f), coords, ws, R);
      CalcPathLengths(model, paths, Q.col(f), ws, L);
    } else {
      CalcLengthsAndMomentArms(model, paths, Q.col(f), coords, ws, L, R);
    }
    lengths.row(f) = L.transpose();
    for (size_t i = 0; i < laws.size(); ++i) {
      const MuscleState st = laws[i].StaticEquilibrium(L[static_cast<Eigen::Index>(i)], *s.activation);
      const double v[6] = {st.fiber_length, st.norm_fiber_length, st.pennation_angle, st.tendon_force, st.active_fiber_force, st.passive_fiber_force};
      for (int k = 0; k < 6; ++k) states[static_cast<size_t>(k)](f, static_cast<Eigen::Index>(i)) = v[k];
    }
    for (int c = 0; c < nc; ++c) arms[static_cast<size_t>(c)].row(f) = R.col(c).transpose();
    cb.Progress(f + 1, frames);
  }
  ToolRun run;
  run.frames = frames;
  run.ms_per_frame = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / frames;
  const std::string base = (std::filesystem::path(s.output_folder) / (model.name + "_MuscleAnalysis_")).string();
  auto add = [&](const std::string& name, Eigen::MatrixXd values, std::vector<std::string> comments) {
    Table t;
    t.name = name;
    t.labels = labels;
    t.time = motion.time;
    t.values = std::move(values);
    t.comments = std::move(comments);
    run.outputs.push_back({base + name + ".sto", std::move(t)});
  };
  const std::vector<std::string> comments = {
      "Units are S.I. units (second, meters, Newtons, ...)",
      s.opensim_moment_arms ? "Moment arms as OpenSim applies them: tension along the contacts held in their bodies (computeMomentArm)."
                            : "Moment arms are -dL/dq with dependent coordinates following their couplers."};
  add("Length", std::move(lengths), comments);
  for (int c = 0; c < nc; ++c)
    add("MomentArm_" + model.coordinates[static_cast<size_t>(coords[static_cast<size_t>(c)])].name, std::move(arms[static_cast<size_t>(c)]), comments);
  for (size_t k = 0; k < states.size(); ++k)
    add(kStates[k], std::move(states[k]),
        {"Units are S.I. units (second, meters, Newtons, ...); angles in radians.",
         "Static equilibrium of fibre and tendon at activation " + std::to_string(*s.activation) + " with the fibre at rest."});
  char line[256];
  std::snprintf(line, sizeof line, "%d frames x %d muscles x %d coordinates, %.3f ms per frame; wrote %d files in %s", frames, nm, nc,
                run.ms_per_frame, static_cast<int>(run.outputs.size()), s.output_folder.c_str());
  run.summary = line;
  return run;
}

}  // namespace msk
