// msk-ma: muscle-tendon lengths and moment arms along a motion (docs/requirements.md §2), written like
// OpenSim's MuscleAnalysis. The tool itself is msk::RunMuscleAnalysisTool.

#include "cli/tool.hpp"
#include "msk/tool/muscle_analysis_tool.hpp"

int main(int argc, char** argv) {
  cli::Tool tool("msk-ma", "Muscle-tendon lengths and moment arms (-dL/dq, couplers followed) along a motion");
  msk::MuscleAnalysisToolSettings s;
  tool.AddModel(s.model_file);
  tool.AddCoordinates(s.coordinates_file);
  tool.AddOutput(s.output_folder, "Output folder");
  auto& app = tool.app();
  app.add_option("--muscles", s.muscles, "Muscles to analyse (default: all)")->delimiter(',');
  app.add_option("--activation", s.activation,
                 "Also write the fibre and tendon state at this activation (static equilibrium, fibre at rest): FiberLength, "
                 "NormalizedFiberLength, PennationAngle, TendonForce, ActiveFiberForce, PassiveFiberForce")
      ->check(CLI::Range(0.0, 1.0));
  app.add_flag("--opensim-moment-arms", s.opensim_moment_arms,
               "Write the moment arms OpenSim applies (its computeMomentArm: the work of the tension along the path's "
               "contacts held in their bodies) instead of -dL/dq; docs/moment_arms.md");
  app.add_option("--paths", s.paths,
                 "How wrapped paths are computed: opensim (the lengths OpenSim 4.6 reports, default), opensim-path (the same path's "
                 "true length), shortest (geodesics over every surface); docs/moment_arms.md")
      ->check(CLI::IsMember({"opensim", "opensim-path", "shortest"}));
  return tool.Run(argc, argv, [&]() { return tool.Finish(msk::RunMuscleAnalysisTool(s, tool.callbacks())); });
}
