// msk-ma: muscle-tendon lengths and moment arms along a motion (docs/requirements.md §2), written like
// OpenSim's MuscleAnalysis: <model>_MuscleAnalysis_Length.sto and one
// <model>_MuscleAnalysis_MomentArm_<coordinate>.sto per independent coordinate.

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "cli/progress.hpp"
#include "cli/tool.hpp"
#include "msk/core/error.hpp"
#include "msk/io/atomic_file.hpp"
#include "msk/io/coordinate_table.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/io/storage_file.hpp"
#include "msk/muscle/force_law.hpp"
#include "msk/path/moment_arm.hpp"
#include "msk/path/opensim_moment_arm.hpp"

int main(int argc, char** argv) {
  cli::Tool tool("msk-ma", "Muscle-tendon lengths and moment arms (-dL/dq, couplers followed) along a motion");
  std::string model_path, coords_path, output;
  std::vector<std::string> muscles;
  double activation = -1;
  bool opensim_arms = false;
  std::string convention = "opensim";
  tool.AddModel(model_path);
  tool.AddCoordinates(coords_path);
  tool.AddOutput(output, "Output folder");
  tool.app().add_option("--muscles", muscles, "Muscles to analyse (default: all)")->delimiter(',');
  tool.app()
      .add_option("--activation", activation,
                  "Also write the fibre and tendon state at this activation (static equilibrium, fibre at rest): FiberLength, "
                  "NormalizedFiberLength, PennationAngle, TendonForce, ActiveFiberForce, PassiveFiberForce")
      ->check(CLI::Range(0.0, 1.0));
  tool.app().add_flag("--opensim-moment-arms", opensim_arms,
                      "Write the moment arms OpenSim applies (its computeMomentArm: the work of the tension along the path's "
                      "contacts held in their bodies) instead of -dL/dq; docs/moment_arms.md");
  tool.app()
      .add_option("--paths", convention,
                  "How wrapped paths are computed: opensim (the lengths OpenSim 4.6 reports, default), opensim-path (the same path's "
                  "true length), shortest (geodesics over every surface); docs/moment_arms.md")
      ->check(CLI::IsMember({"opensim", "opensim-path", "shortest"}));
  return tool.Run(argc, argv, [&]() {
    msk::Model model = msk::ReadOsim(model_path);
    model.path_convention = convention == "shortest" ? msk::PathConvention::kShortest
                            : convention == "opensim-path" ? msk::PathConvention::kOpenSimPath
                                                           : msk::PathConvention::kOpenSim;
    const msk::Table motion = msk::ReadStorage(coords_path);
    Eigen::MatrixXd Q;
    try {
      Q = msk::CoordinatesFromTable(model, motion);
    } catch (const std::invalid_argument& e) {
      throw msk::ParseError(coords_path, e.what());
    }
    std::vector<int> sel;
    if (muscles.empty()) {
      for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) sel.push_back(m);
    } else {
      for (const auto& n : muscles) {
        const int m = model.FindMuscle(n);
        if (m < 0) throw std::invalid_argument("--muscles: the model has no muscle '" + n + "'");
        sel.push_back(m);
      }
    }
    std::vector<msk::MuscleForceLaw> laws;
    if (activation >= 0)
      for (int m : sel) laws.emplace_back(model.muscles[static_cast<size_t>(m)]);
    const char* kStates[] = {"FiberLength", "NormalizedFiberLength", "PennationAngle", "TendonForce", "ActiveFiberForce", "PassiveFiberForce"};
    std::vector<Eigen::MatrixXd> states;
    std::vector<const msk::PathDescription*> paths;
    std::vector<std::string> labels;
    for (int m : sel) {
      paths.push_back(&model.muscles[static_cast<size_t>(m)].path);
      labels.push_back(model.muscles[static_cast<size_t>(m)].name);
    }
    const std::vector<int> coords = model.IndependentCoordinates();
    const int frames = motion.num_frames(), nm = static_cast<int>(sel.size()), nc = static_cast<int>(coords.size());
    Eigen::MatrixXd lengths(frames, nm);
    std::vector<Eigen::MatrixXd> arms(static_cast<size_t>(nc), Eigen::MatrixXd(frames, nm));
    if (activation >= 0) states.assign(6, Eigen::MatrixXd(frames, nm));
    msk::PathWorkspace ws(model);
    Eigen::VectorXd L(nm);
    Eigen::MatrixXd R(nm, nc);
    cli::Progress progress(tool.show_progress(), "msk-ma", frames);
    const auto start = std::chrono::steady_clock::now();
    for (int f = 0; f < frames; ++f) {
      if (opensim_arms) {
        msk::CalcOpenSimAppliedMomentArms(model, paths, Q.col(f), coords, ws, R);
        msk::CalcPathLengths(model, paths, Q.col(f), ws, L);
      } else {
        msk::CalcLengthsAndMomentArms(model, paths, Q.col(f), coords, ws, L, R);
      }
      lengths.row(f) = L.transpose();
      for (size_t i = 0; i < laws.size(); ++i) {
        const msk::MuscleState st = laws[i].StaticEquilibrium(L[static_cast<Eigen::Index>(i)], activation);
        const double v[6] = {st.fiber_length, st.norm_fiber_length, st.pennation_angle, st.tendon_force, st.active_fiber_force, st.passive_fiber_force};
        for (int k = 0; k < 6; ++k) states[static_cast<size_t>(k)](f, static_cast<Eigen::Index>(i)) = v[k];
      }
      for (int c = 0; c < nc; ++c) arms[static_cast<size_t>(c)].row(f) = R.col(c).transpose();
      progress.Update(f + 1);
    }
    progress.Finish();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / frames;
    std::filesystem::create_directories(output);
    const std::string base = (std::filesystem::path(output) / (model.name + "_MuscleAnalysis_")).string();
    msk::StagedOutputs out;
    auto table = [&](const std::string& name, const Eigen::MatrixXd& values) {
      msk::Table t;
      t.name = name;
      t.labels = labels;
      t.time = motion.time;
      t.values = values;
      t.comments = {"Units are S.I. units (second, meters, Newtons, ...)",
                    opensim_arms ? "Moment arms as OpenSim applies them: tension along the contacts held in their bodies (computeMomentArm)."
                                 : "Moment arms are -dL/dq with dependent coordinates following their couplers."};
      return t;
    };
    const msk::Table lt = table("Length", lengths);
    out.Stage(base + "Length.sto", [&](std::ostream& o) { msk::WriteStorage(o, lt); });
    for (int c = 0; c < nc; ++c) {
      const std::string name = model.coordinates[static_cast<size_t>(coords[static_cast<size_t>(c)])].name;
      const msk::Table mt = table("MomentArm_" + name, arms[static_cast<size_t>(c)]);
      out.Stage(base + "MomentArm_" + name + ".sto", [&](std::ostream& o) { msk::WriteStorage(o, mt); });
    }
    for (size_t k = 0; k < states.size(); ++k) {
      msk::Table st = table(kStates[k], states[k]);
      st.comments = {"Units are S.I. units (second, meters, Newtons, ...); angles in radians.",
                     "Static equilibrium of fibre and tendon at activation " + std::to_string(activation) + " with the fibre at rest."};
      out.Stage(base + kStates[k] + ".sto", [st](std::ostream& o) { msk::WriteStorage(o, st); });
    }
    out.Commit();
    char line[256];
    std::snprintf(line, sizeof line, "%d frames x %d muscles x %d coordinates, %.3f ms per frame; wrote %d files in %s", frames, nm, nc, ms,
                  nc + 1 + static_cast<int>(states.size()), output.c_str());
    tool.Info(line);
    return cli::kExitOk;
  });
}
