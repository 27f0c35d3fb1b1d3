// msk-fk: marker trajectories (and optionally body poses) along a motion (docs/requirements.md §1).

#include <cmath>
#include <cstdio>

#include "cli/progress.hpp"
#include "cli/tool.hpp"
#include "msk/core/error.hpp"
#include "msk/io/coordinate_table.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/io/storage_file.hpp"
#include "msk/io/trc_file.hpp"
#include "msk/model/kinematics.hpp"

int main(int argc, char** argv) {
  cli::Tool tool("msk-fk", "Marker trajectories and body poses along a motion (forward kinematics)");
  std::string model_path, coordinates, output, units = "mm", bodies;
  tool.AddModel(model_path);
  tool.AddCoordinates(coordinates);
  tool.AddOutput(output, "Marker trajectories (.trc)");
  tool.app().add_option("--units", units, "Length unit of the .trc: mm or m")->capture_default_str();
  tool.app().add_option("--bodies", bodies, "Also write body origins (m) and x-y-z body-fixed orientations (deg) (.sto)");
  return tool.Run(argc, argv, [&]() {
    cli::RefuseOverwrite(output, {model_path, coordinates});
    cli::RefuseOverwrite(bodies, {model_path, coordinates, output});
    const msk::LengthUnit unit = msk::ParseLengthUnit(units);
    const msk::Model model = msk::ReadOsim(model_path);
    for (const auto& w : model.warnings) tool.Warn(w);
    const msk::Table motion = msk::ReadStorage(coordinates);
    if (motion.num_frames() == 0) throw msk::ParseError(coordinates, "the motion has no frames");
    Eigen::MatrixXd q;
    try {
      q = msk::CoordinatesFromTable(model, motion);
    } catch (const std::invalid_argument& e) {
      throw msk::ParseError(coordinates, e.what());
    }
    msk::KinematicsWorkspace ws(model);
    msk::MarkerTable markers;
    for (const auto& m : model.markers) markers.marker_names.push_back(m.name);
    const int n = motion.num_frames();
    markers.time = motion.time;
    markers.positions.resize(n, 3 * model.markers.size());
    const double dt = n > 1 ? (motion.time[n - 1] - motion.time[0]) / (n - 1) : 0.0;
    markers.data_rate = markers.camera_rate = markers.orig_data_rate = dt > 0 ? std::round(1.0 / dt * 1e6) / 1e6 : 0.0;
    markers.orig_num_frames = n;
    markers.units = unit;
    msk::Table body_table;
    body_table.name = "BodyKinematics";
    body_table.in_degrees = true;
    body_table.time = motion.time;
    for (const auto& b : model.bodies)
      for (const char* s : {"_X", "_Y", "_Z", "_Ox", "_Oy", "_Oz"}) body_table.labels.push_back(b.name + s);
    body_table.values.resize(n, body_table.labels.size());
    Eigen::Matrix3Xd p(3, model.markers.size());
    cli::Progress progress(tool.show_progress(), "msk-fk", n);
    const double scale = 1.0 / msk::MetresPer(unit);
    for (int f = 0; f < n; ++f) {
      msk::CalcBodyPoses(model, ws, q.col(f));
      msk::CalcMarkerPositions(model, ws, p);
      markers.frame_numbers.push_back(f + 1);
      for (int k = 0; k < p.cols(); ++k) markers.positions.block<1, 3>(f, 3 * k) = p.col(k).transpose() * scale;
      // Orientation as OpenSim reports bodies: body-fixed x-y-z angles.
      for (int b = 0; b < model.num_bodies(); ++b) {
        body_table.values.block<1, 3>(f, 6 * b) = ws.X_GB[b].translation().transpose();
        body_table.values.block<1, 3>(f, 6 * b + 3) = ws.X_GB[b].linear().eulerAngles(0, 1, 2).transpose() * (180.0 / M_PI);
      }
      progress.Update(f + 1);
    }
    progress.Finish();
    msk::WriteTrc(output, markers);
    if (!bodies.empty()) msk::WriteStorage(bodies, body_table);
    tool.Info("wrote " + std::to_string(n) + " frames of " + std::to_string(model.markers.size()) + " markers to " + output);
    return cli::kExitOk;
  });
}
