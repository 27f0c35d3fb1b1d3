// msk-trial: the coupled human-arm/robot trial end to end (trial::AnalyseTrial): robot FK → handle pose →
// the load on the hand from the force-torque readings → IK from the markers → ID with that
// load → EMG envelopes → grip estimate → static optimisation with the forearm muscles held at
// the grip estimate → pHRIP intent when a model is given → a report (Markdown), with every
// stage checked against the truth when the manifest carries one (a simulated trial from phri-sim).

#include <cstdio>
#include <filesystem>

#include "cli/tool.hpp"
#include "msk/io/atomic_file.hpp"
#include "msk/io/storage_file.hpp"
#include "trial/analysis.hpp"
#include "trial/hand_load_files.hpp"

int main(int argc, char** argv) {
  cli::Tool tool("msk-trial", "Analyse a coupled arm/robot trial end to end (hand load, IK, ID, EMG, grip, SO) into a report");
  std::string manifest_path, output;
  // 2 Hz for every coordinate: of 1.5, 2, 2.5, 3 Hz and a per-coordinate cutoff by Winter's
  // residual analysis ("auto"), 2 Hz gave the smallest ID error on 30 simulated 1 mm-noise
  // trials (docs/coupled_trial.md). A Fitts reach of 1.1–1.5 s lives below it. Per-coordinate
  // cutoffs lose because a coordinate's torque also carries the others' accelerations (the
  // mass matrix couples them), so one noisy coordinate spoils all.
  std::string lowpass = "2";
  bool free_thorax = false, handle_constraint = true;
  double handle_weight = 100;
  auto& app = tool.app();
  app.add_option("--manifest", manifest_path, "Trial manifest (.json, e.g. from phri-sim)")->required();
  tool.AddOutput(output, "Output folder: report.md, hand load, ik.mot, id.sto, activations");
  app.add_option("--lowpass", lowpass,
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
  app.add_flag("--free-thorax", free_thorax, "Do not hold the thorax (groundthorax) at its default pose");
  app.add_flag("!--no-handle-constraint", handle_constraint,
               "Do not pull the hand's Handle marker onto the grip point the robot reports (on by default when the model has that marker)");
  app.add_option("--handle-weight", handle_weight, "Weight of the handle constraint relative to a marker")->capture_default_str();
  std::string intent_model, intent_method = "force";
  double intent_fraction = 0.3;
  app.add_option("--intent-model", intent_model, "pHRIP model (.json from phri-mp train): infer the reach's continuation from its first part");
  app.add_option("--intent-fraction", intent_fraction, "Fraction of the movement the intent model observes")
      ->check(CLI::Range(0.05, 0.95))
      ->capture_default_str();
  app.add_option("--intent-method", intent_method, "force (pHRIP), trajectory (IP) or force-trajectory")
      ->check(CLI::IsMember({"force", "trajectory", "force-trajectory"}))
      ->capture_default_str();
  return tool.Run(argc, argv, [&]() -> int {
    trial::TrialAnalysisOptions o;
    o.lowpass = lowpass;
    o.free_thorax = free_thorax;
    o.handle_constraint = handle_constraint;
    o.handle_weight = handle_weight;
    o.intent_model = intent_model;
    o.intent_method = intent_method;
    o.intent_fraction = intent_fraction;
    const trial::TrialAnalysis a = trial::AnalyseTrial(manifest_path, o);
    // Outputs, all or nothing.
    std::filesystem::create_directories(output);
    auto p = [&](const char* n) { return (std::filesystem::path(output) / n).string(); };
    msk::StagedOutputs out;
    trial::StageHandLoad(out, p("hand_load_ExternalLoads.xml"), a.hand_body, a.hand_load);
    out.Stage(p("ik.mot"), [&](std::ostream& s) { msk::WriteStorage(s, a.coordinates); });
    out.Stage(p("id.sto"), [&](std::ostream& s) { msk::WriteStorage(s, a.generalized_forces); });
    out.Stage(p("StaticOptimization_activation.sto"), [&](std::ostream& s) { msk::WriteStorage(s, a.activations); });
    if (a.emg_envelopes.num_frames() > 0) out.Stage(p("emg_envelopes.sto"), [&](std::ostream& s) { msk::WriteStorage(s, a.emg_envelopes, 9); });
    if (a.intent.num_frames() > 0) out.Stage(p("intent.sto"), [&](std::ostream& s) { msk::WriteStorage(s, a.intent); });
    out.Stage(p("report.md"), [&](std::ostream& s) { s << a.report; });
    out.Commit();
    int passed = 0;
    for (const auto& c : a.checks) passed += c.first;
    char line[512];
    std::snprintf(line, sizeof line, "%d/%zu checks pass; analysed in %.2f s; wrote %s", passed, a.checks.size(), a.seconds, p("report.md").c_str());
    tool.Info(line);
    // The contract of every tool: 1 when some frame failed (the report says how many).
    if (a.ik_failed + a.so_failed > 0)
      return tool.FramesFailed(std::to_string(a.ik_failed) + " IK and " + std::to_string(a.so_failed) + " SO frames failed (see the report)");
    return cli::kExitOk;
  });
}
