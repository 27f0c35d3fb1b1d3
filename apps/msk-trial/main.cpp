// msk-trial: the coupled human-arm/robot trial end to end (trial::AnalyseTrial): robot FK → handle pose →
// the load on the hand from the force-torque readings → IK from the markers → ID with that
// load → EMG envelopes → FDP/EDC activation per frame from the participant's grip calibration →
// static optimisation with them held → pHRIP intent when a model is given → a report (Markdown), with every
// stage checked against the truth when the manifest carries one (a simulated trial from phri-sim).

#include <cstdio>

#include "cli/tool.hpp"
#include "trial/analysis.hpp"

int main(int argc, char** argv) {
  cli::Tool tool("msk-trial", "Analyse a coupled arm/robot trial end to end (hand load, IK, ID, EMG, grip, SO) into a report");
  std::string manifest_path, output;
  trial::TrialAnalysisOptions o;  // its defaults are the flags' (the 2 Hz cutoff: docs/coupled_trial.md)
  auto& app = tool.app();
  app.add_option("--manifest", manifest_path, "Trial manifest (.json, e.g. from phri-sim)")->required();
  tool.AddModel(o.arm_model, false)->description("The participant's arm model (.osim) instead of the manifest's (its edits still apply)");
  tool.AddOutput(output, "Output folder: report.md, hand load, ik.mot, id.sto, activations");
  app.add_option("--lowpass", o.lowpass,
                 "Low-pass cutoff for the coordinates before ID and SO: Hz (negative: none), or auto (per coordinate, Winter's residual analysis)")
      ->check([](const std::string& v) {
        if (v == "auto") return std::string();
        try {
          size_t used = 0;
          std::stod(v, &used);
          if (used == v.size()) return std::string();
        } catch (const std::exception&) {
        }
        return "--lowpass takes a number (Hz) or auto, not '" + v + "'";
      })
      ->capture_default_str();
  app.add_flag("--free-thorax", o.free_thorax, "Do not hold the thorax (groundthorax) at its default pose");
  app.add_flag("!--no-handle-constraint", o.handle_constraint,
               "Do not pull the hand's Handle marker onto the grip point the robot reports (on by default when the model has that marker)");
  app.add_option("--handle-weight", o.handle_weight, "Weight of the handle constraint relative to a marker")->capture_default_str();
  app.add_option("--grip-calibration", o.grip_calibration,
                 "The participant's grip calibration (grip_model.json from msk-emg session): its ranges and grip model set FDP/EDC per frame "
                 "(default: the manifest's grip_calibration; neither: SO solves them)")
      ->check(CLI::ExistingFile);
  app.add_option("--grip-source", o.grip_source, "emg: the trial's own range-normalised FDP (thesis §5.3.6); force: the grip force through the grip model")
      ->check(CLI::IsMember({"emg", "force"}))
      ->capture_default_str();
  app.add_option("--intent-model", o.intent_model, "pHRIP model (.json from phri-mp train): infer the reach's continuation from its first part");
  app.add_option("--intent-fraction", o.intent_fraction, "Fraction of the movement the intent model observes")
      ->check(CLI::Range(0.05, 0.95))
      ->capture_default_str();
  app.add_option("--intent-samples", o.intent_samples, "Posterior samples of the intent: their mean and 95 % band in intent.sto (and the hand-path plot)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  app.add_option("--intent-method", o.intent_method, "force (pHRIP), trajectory (IP) or force-trajectory")
      ->check(CLI::IsMember({"force", "trajectory", "force-trajectory"}))
      ->capture_default_str();
  return tool.Run(argc, argv, [&]() -> int {
    const trial::TrialAnalysis a = trial::AnalyseTrial(manifest_path, o);
    const std::string report = trial::WriteTrialAnalysis(a, output);
    int passed = 0;
    for (const auto& c : a.checks) passed += c.first;
    char line[512];
    std::snprintf(line, sizeof line, "%d/%zu checks pass; analysed in %.2f s; wrote %s", passed, a.checks.size(), a.seconds, report.c_str());
    tool.Info(line);
    // The contract of every tool: 1 when some frame failed (the report says how many).
    if (a.ik_failed + a.so_failed > 0)
      return tool.FramesFailed(std::to_string(a.ik_failed) + " IK and " + std::to_string(a.so_failed) + " SO frames failed (see the report)");
    return cli::kExitOk;
  });
}
