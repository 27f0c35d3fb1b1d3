// phri-sim: a simulated coupled human-arm/robot trial with known truth (issue 11): markers,
// robot joint states, the handle's force-torque readings, sEMG and grip force, and the true
// joint angles, torques, activations and hand load, listed in a manifest for msk-trial.

#include "cli/phri_tool.hpp"
#include "trial/simulation.hpp"

int main(int argc, char** argv) {
  cli::PhriTool tool("phri-sim", "Simulate a coupled arm/robot reaching trial with known truth");
  trial::TrialSpec s;
  tool.AddModel(s.arm_model);
  auto& app = tool.app();
  app.add_option("--robot", s.robot_model, "Robot URDF (base .. right_hand)")->required()->check(CLI::ExistingFile);
  app.add_option("--handle", s.handle, "Handle description (.json)")->required()->check(CLI::ExistingFile);
  app.add_option("--distance", s.distance, "Fitts distance, m (thesis: 0.12, 0.18, 0.24)")->check(CLI::Range(0.01, 0.5))->capture_default_str();
  app.add_option("--width", s.width, "Fitts target width, m (0.01875, 0.0375, 0.05625)")->check(CLI::Range(0.001, 0.2))->capture_default_str();
  app.add_option("--direction", s.direction, "Reach direction in the horizontal plane, deg from the robot's +x")->capture_default_str();
  app.add_option("--marker-noise", s.marker_noise, "Marker noise, m (standard deviation per coordinate)")->check(CLI::Range(0.0, 0.05))->capture_default_str();
  app.add_option("--grip", s.grip_level, "Grip level held, fraction of MVC (0.33, 0.66, 1)")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  app.add_option("--admittance-gain", s.admittance_gain, "Admittance gain K_a, (m/s)/N")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--fitts-a", s.fitts_a, "Fitts intercept a, s (default: mean of thesis Table 4.1)")->check(CLI::Range(0.0, 5.0))->capture_default_str();
  app.add_option("--fitts-b", s.fitts_b, "Fitts slope b, s/bit (default: mean of thesis Table 4.1)")->check(CLI::Range(0.0, 2.0))->capture_default_str();
  app.add_option("--home", s.home, "Robot joint angles at the start, rad")->delimiter(',');
  app.add_option("--seed", s.seed, "Random seed (marker and EMG noise)")->capture_default_str();
  app.add_flag("--firm-grip", s.firm_grip, "The hand keeps its pose in the handle's frame (the manifest records it for msk-trial); needs --arm-model as-given, whose forearm can turn");
  std::string arm_model = "thesis";
  app.add_option("--arm-model", arm_model,
                 "thesis: the grip-strength experiments' model (seed §5.3.6, §5.1: pro_sup and deviation locked at 0, placeholder "
                 "bodies' mass properties 1e-8); as-given: the .osim as it is (thorax held either way)")
      ->check(CLI::IsMember({"thesis", "as-given"}))
      ->capture_default_str();
  tool.AddOutput(s.output, "Output folder (trial.json and the data files)");
  return tool.Run(argc, argv, [&]() {
    if (arm_model == "as-given") s.arm_edits = trial::TrialArmEdits{};
    tool.Info(trial::SimulateTrial(s));
    return cli::kExitOk;
  });
}
