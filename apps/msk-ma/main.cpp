// msk-ma: muscle-tendon lengths and moment arms along a motion (SPEC §2), written like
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
#include "msk/path/moment_arm.hpp"

int main(int argc, char** argv) {
  cli::Tool tool("msk-ma", "Muscle-tendon lengths and moment arms (-dL/dq, couplers followed) along a motion");
  std::string model_path, coords_path, output;
  std::vector<std::string> muscles;
  tool.AddModel(model_path);
  tool.AddCoordinates(coords_path);
  tool.AddOutput(output, "Output folder");
  tool.app().add_option("--muscles", muscles, "Muscles to analyse (default: all)")->delimiter(',');
  return tool.Run(argc, argv, [&]() {
    const msk::Model model = msk::ReadOsim(model_path);
    const msk::Table motion = msk::ReadStorage(coords_path);
    const Eigen::MatrixXd Q = msk::CoordinatesFromTable(model, motion);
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
    msk::PathWorkspace ws(model);
    Eigen::VectorXd L(nm);
    Eigen::MatrixXd R(nm, nc);
    cli::Progress progress(tool.show_progress(), "msk-ma", frames);
    const auto start = std::chrono::steady_clock::now();
    for (int f = 0; f < frames; ++f) {
      msk::CalcLengthsAndMomentArms(model, paths, Q.col(f), coords, ws, L, R);
      lengths.row(f) = L.transpose();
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
      t.comments = {"Units are S.I. units (second, meters, Newtons, ...)", "Moment arms are -dL/dq with dependent coordinates following their couplers."};
      return t;
    };
    const msk::Table lt = table("Length", lengths);
    out.Stage(base + "Length.sto", [&](std::ostream& o) { msk::WriteStorage(o, lt); });
    for (int c = 0; c < nc; ++c) {
      const std::string name = model.coordinates[static_cast<size_t>(coords[static_cast<size_t>(c)])].name;
      const msk::Table mt = table("MomentArm_" + name, arms[static_cast<size_t>(c)]);
      out.Stage(base + "MomentArm_" + name + ".sto", [&](std::ostream& o) { msk::WriteStorage(o, mt); });
    }
    out.Commit();
    char line[256];
    std::snprintf(line, sizeof line, "%d frames x %d muscles x %d coordinates, %.3f ms per frame; wrote %d files in %s", frames, nm, nc, ms,
                  nc + 1, output.c_str());
    tool.Info(line);
    return cli::kExitOk;
  });
}
