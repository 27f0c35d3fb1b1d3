// msk-view's export (issue 27): a 2 s MoBL-ARMS trial at 100 Hz (50 muscles, its markers, the
// Sawyer with its meshes) from files to .glb. Counters: the file's size and frames.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "view/trial_export.hpp"

namespace {

view::ExportInputs MoblTrial() {
  const std::string root = MSK_SOURCE_DIR;
  view::ExportInputs in;
  in.model = root + "/models/mobl_arms/MOBL_ARMS_41.osim";
  in.coordinates = root + "/tests/reference/opensim-4.6/mobl/synthetic_motion.mot";
  in.markers = root + "/tests/reference/opensim-4.6/mobl/synthetic_markers.trc";
  in.robot = root + "/models/sawyer/sawyer.urdf";
  in.handle = root + "/models/sawyer/handle.json";
  in.robot_in_ground = {-0.74, -0.08, 0.59, -1.5707963267948966, 0, 0};
  return in;
}

void BM_ExportMoblTrial(benchmark::State& state) {
  const view::ExportInputs in = MoblTrial();
  const std::string out = (std::filesystem::temp_directory_path() / "bench_view_mobl.glb").string();
  view::ExportReport r;
  for (auto _ : state) r = view::ExportTrial(in, out);
  state.counters["MB"] = static_cast<double>(r.glb.bytes) / 1e6;
  state.counters["frames"] = r.frames;
  state.counters["muscles"] = 50;
  std::filesystem::remove(out);
}
BENCHMARK(BM_ExportMoblTrial)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
