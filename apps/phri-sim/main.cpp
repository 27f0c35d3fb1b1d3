// phri-sim: a simulated coupled human-arm/robot trial with known truth (issue 11): markers,
// robot joint states, the handle's force-torque readings, sEMG and grip force, and the true
// joint angles, torques, activations and hand load, listed in a manifest for msk-trial.
// `phri-sim grip-session`: a participant's grip calibration session (thesis §5.3.1–5.3.3) for
// msk-emg session, and the participant the trial's sEMG is then generated for.

#include "blocks_command.hpp"
#include "sim_commands.hpp"
#include "cli/tool.hpp"
#include "trial/simulation.hpp"

int main(int argc, char** argv) {
  cli::Tool tool("phri-sim", "Simulate a coupled arm/robot reaching trial with known truth");
  trial::TrialSpec s;
  // The trial's flags are required unless a subcommand runs instead (checked below: CLI11 would
  // demand a parent's required options for its subcommands too).
  tool.AddModel(s.arm_model, false);
  auto& app = tool.app();
  app.require_subcommand(0, 1);
  app.add_option("--robot", s.robot_model, "Robot URDF (base .. right_hand)")->check(CLI::ExistingFile);
  app.add_option("--handle", s.handle, "Handle description (.json)")->check(CLI::ExistingFile);
  app.add_option("--distance", s.distance, "Fitts distance, m (thesis: 0.12, 0.18, 0.24)")->check(CLI::Range(0.01, 0.5))->capture_default_str();
  app.add_option("--width", s.width, "Fitts target width, m (0.01875, 0.0375, 0.05625)")->check(CLI::Range(0.001, 0.2))->capture_default_str();
  app.add_option("--direction", s.direction, "Reach direction in the horizontal plane, deg from the robot's +x")->capture_default_str();
  app.add_option("--elevation", s.elevation, "Reach angle above the horizontal plane, deg (the distance is along the reach)")
      ->check(CLI::Range(-60.0, 60.0))
      ->capture_default_str();
  app.add_option("--marker-noise", s.marker_noise, "Marker noise, m (standard deviation per coordinate)")->check(CLI::Range(0.0, 0.05))->capture_default_str();
  app.add_option("--grip", s.grip_level, "Grip level held, fraction of MVC (0.33, 0.66, 1)")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  app.add_option("--admittance-gain", s.admittance_gain, "Admittance gain K_a, (m/s)/N")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--fitts-a", s.fitts_a, "Fitts intercept a, s (default: mean of thesis Table 4.1)")->check(CLI::Range(0.0, 5.0))->capture_default_str();
  app.add_option("--fitts-b", s.fitts_b, "Fitts slope b, s/bit (default: mean of thesis Table 4.1)")->check(CLI::Range(0.0, 2.0))->capture_default_str();
  app.add_option("--home", s.home, "Robot joint angles at the start, rad")->delimiter(',');
  app.add_option("--seed", s.seed, "Random seed (marker and EMG noise)")->capture_default_str();
  app.add_option("--participant", s.participant,
                 "A participant's truth.json from phri-sim grip-session: the trial's FDP/EDC sEMG on that participant's electrodes and "
                 "grip relation (default: a nominal participant)")
      ->check(CLI::ExistingFile);
  app.add_option("--participant-id", s.participant_id, "Who the manifest's conditions name (default: the --participant's id, else P01)");
  app.add_flag("--firm-grip", s.firm_grip, "The hand keeps its pose in the handle's frame (the manifest records it for msk-trial); needs --arm-model as-given, whose forearm can turn");
  std::string arm_model = "thesis";
  app.add_option("--arm-model", arm_model,
                 "thesis: the grip-strength experiments' model (seed §5.3.6, §5.1: pro_sup and deviation locked at 0, placeholder "
                 "bodies' mass properties 1e-8); as-given: the .osim as it is (thorax held either way)")
      ->check(CLI::IsMember({"thesis", "as-given"}))
      ->capture_default_str();
  tool.AddOutput(s.output, "Output folder (trial.json and the data files)", false);

  GripSessionArgs grip_args;
  CLI::App* grip = AddGripSessionCommand(app, grip_args);
  trial::StudySpec study_spec;
  CLI::App* study = AddStudyCommand(app, study_spec);
  BlocksArgs blocks_args;
  CLI::App* blocks = AddBlocksCommand(app, blocks_args);

  return tool.Run(argc, argv, [&]() {
    if (blocks->parsed()) return static_cast<cli::ExitCode>(RunBlocks(tool, blocks_args));
    if (study->parsed()) return static_cast<cli::ExitCode>(RunStudy(tool, study_spec));
    if (grip->parsed()) return static_cast<cli::ExitCode>(RunGripSession(tool, grip_args));
    for (const auto& [value, flag] : {std::pair{&s.arm_model, "--model"}, {&s.robot_model, "--robot"}, {&s.handle, "--handle"}, {&s.output, "--output"}})
      if (value->empty()) throw std::invalid_argument(std::string(flag) + " is required (or run a subcommand: grip-session)");
    if (arm_model == "as-given") s.arm_edits = trial::TrialArmEdits{};
    tool.Info(trial::SimulateTrial(s));
    return cli::kExitOk;
  });
}
