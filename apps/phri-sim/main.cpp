// phri-sim: a simulated coupled human-arm/robot trial with known truth (issue 11): markers,
// robot joint states, the handle's force-torque readings, sEMG and grip force, and the true
// joint angles, torques, activations and hand load, listed in a manifest for msk-trial.
// `phri-sim grip-session`: a participant's grip calibration session (thesis §5.3.1–5.3.3) for
// msk-emg session, and the participant the trial's sEMG is then generated for.

#include "cli/phri_tool.hpp"
#include "cli/progress.hpp"
#include "trial/grip_session_simulation.hpp"
#include "trial/simulation.hpp"
#include "trial/study_simulation.hpp"

int main(int argc, char** argv) {
  cli::PhriTool tool("phri-sim", "Simulate a coupled arm/robot reaching trial with known truth");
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

  trial::GripSessionSpec g;
  std::string session_output;
  CLI::App* grip = app.add_subcommand("grip-session", "A grip calibration session with known truth: 12 isometric and 6 exercise trials of raw FDP/EDC sEMG "
                                                      "and grip force, session.json for msk-emg session, truth.json");
  grip->add_option("--participant", g.participant, "Participant id")->capture_default_str();
  grip->add_option("--seed", g.seed, "Random seed (the participant's truth is drawn from it)")->capture_default_str();
  grip->add_option("--fatigue", g.fatigue, "Drop of the sEMG spectrum from the first to the last trial (0.1: 10 %)")
      ->check(CLI::Range(0.0, 0.5))
      ->capture_default_str();
  grip->add_option("--outliers", g.outliers, "66/100 % isometric trials whose FDP electrode slips (planted outliers, at most 8)")
      ->check(CLI::Range(0, 8))
      ->capture_default_str();
  grip->add_option("--duration", g.duration, "Seconds per trial")->check(CLI::Range(6.0, 60.0))->capture_default_str();
  grip->add_option("--cue", g.cue, "Visual cue, s into the trial (the relaxed hold before it gives the rest level)")->check(CLI::Range(1.0, 20.0))->capture_default_str();
  grip->add_option("--hold", g.hold, "Seconds of squeeze from the cue")->check(CLI::Range(1.0, 30.0))->capture_default_str();
  grip->add_option("-o,--output", session_output, "Output folder")->required();

  trial::StudySpec st;
  CLI::App* study = app.add_subcommand("study", "A whole synthetic study with per-participant truth: arm models, grip sessions, Fitts reaches over "
                                                "3 x 3 distances and widths, two-target intent reaches, and study.yaml for workflow/Snakefile");
  study->add_option("--participants", st.participants, "How many participants")->check(CLI::Range(1, 99))->capture_default_str();
  study->add_option("--seed", st.seed, "Random seed (every participant's truth and every trial's noise)")->capture_default_str();
  study->add_option("--repetitions", st.repetitions, "Fitts reaches per distance and width")->check(CLI::Range(1, 20))->capture_default_str();
  study->add_option("--distances", st.distances, "Fitts distances, m")->delimiter(',')->check(CLI::Range(0.01, 0.5))->capture_default_str();
  study->add_option("--fitts-direction", st.fitts_direction, "Direction of the Fitts reaches, deg from the robot's +x")->capture_default_str();
  study->add_option("--widths", st.widths, "Fitts widths, m")->delimiter(',')->check(CLI::Range(0.001, 0.2))->capture_default_str();
  study->add_option("--intent-reaches", st.intent_reaches, "Reaches per intent target (the last of each is the test reach)")
      ->check(CLI::Range(2, 50))
      ->capture_default_str();
  study->add_option("--marker-noise", st.marker_noise, "Marker noise, m")->check(CLI::Range(0.0, 0.05))->capture_default_str();
  study->add_option("--mobl", st.mobl_model, "MoBL-ARMS 4.1 (.osim) the participants' arms are made from")->required()->check(CLI::ExistingFile);
  study->add_option("--robot", st.robot_model, "Robot URDF")->required()->check(CLI::ExistingFile);
  study->add_option("--handle", st.handle, "Handle description (.json)")->required()->check(CLI::ExistingFile);
  study->add_option("-o,--output", st.output, "Study folder (study.yaml and one folder per participant)")->required();

  return tool.Run(argc, argv, [&]() {
    if (study->parsed()) {
      const long trials = static_cast<long>(st.participants) *
                          static_cast<long>(st.distances.size() * st.widths.size() * static_cast<std::size_t>(st.repetitions) +
                                            st.intent_directions.size() * static_cast<std::size_t>(st.intent_reaches));
      cli::Progress progress(tool.show_progress(), "phri-sim study", trials);
      const std::string summary = trial::SimulateStudy(st, [&](int done, int) { progress.Update(done); });
      progress.Finish();
      tool.Info(summary);
      return cli::kExitOk;
    }
    if (grip->parsed()) {
      if (g.cue + g.hold > g.duration - 0.5) throw std::invalid_argument("--cue + --hold must end at least 0.5 s before --duration");
      const trial::SimulatedGripSession sim = trial::SimulateGripSession(g);
      trial::WriteGripSession(sim, session_output);
      tool.Info(std::to_string(sim.session.trials.size()) + " trials of participant " + g.participant + " (" +
                std::to_string(sim.outlier_trials.size()) + " planted outliers) in " + session_output + "/session.json");
      return cli::kExitOk;
    }
    for (const auto& [value, flag] : {std::pair{&s.arm_model, "--model"}, {&s.robot_model, "--robot"}, {&s.handle, "--handle"}, {&s.output, "--output"}})
      if (value->empty()) throw std::invalid_argument(std::string(flag) + " is required (or run a subcommand: grip-session)");
    if (arm_model == "as-given") s.arm_edits = trial::TrialArmEdits{};
    tool.Info(trial::SimulateTrial(s));
    return cli::kExitOk;
  });
}
