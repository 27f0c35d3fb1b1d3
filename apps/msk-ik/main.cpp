// msk-ik: marker-based inverse kinematics (docs/requirements.md §4) with OpenSim's file formats.

#include <cstdio>

#include "cli/tool.hpp"
#include "ik_run.hpp"

int main(int argc, char** argv) {
  cli::Tool tool("msk-ik", "Inverse kinematics: joint angles from marker trajectories, frame by frame");
  msk_ik::Inputs in;
  tool.AddModel(in.model, false);
  tool.AddMarkers(in.markers, false);
  tool.AddOutput(in.output, "Coordinates (.mot, degrees, OpenSim layout)", false);
  auto& app = tool.app();
  app.add_option("--setup", in.setup, "OpenSim IK setup (.xml): model, markers, tasks, time range; flags override it");
  app.add_option("--weights", in.weights, "Marker weights name=w (0 leaves a marker out)")->delimiter(',');
  app.add_option("--time-range", in.time_range, "First and last time, s")->expected(2);
  app.add_option("--lock", in.lock, "Hold coordinates at a value: name=value (degrees for rotations)")->delimiter(',');
  app.add_option("--errors", in.errors, "Marker errors per frame (.sto; default <output>_ik_marker_errors.sto)");
  app.add_option("--max-iterations", in.max_iterations, "Levenberg-Marquardt iterations per frame")->capture_default_str();
  return tool.Run(argc, argv, [&]() -> int {
    const msk_ik::Summary s = msk_ik::Run(in, tool.show_progress());
    char line[512];
    std::snprintf(line, sizeof line, "%d frames, %.3f ms per frame, marker error RMS <= %.4f mm, max %.4f mm; wrote %s", s.frames,
                  s.ms_per_frame, 1e3 * s.worst_rms, 1e3 * s.worst_max, s.outputs.c_str());
    tool.Info(line);
    if (s.failed > 0) {
      return tool.FramesFailed(std::to_string(s.failed) + " of " + std::to_string(s.frames) + " frames did not converge (see the status column of the errors file)");
    }
    return cli::kExitOk;
  });
}
