#include "sim_commands.hpp"

#include <stdexcept>

#include "cli/progress.hpp"

CLI::App* AddGripSessionCommand(CLI::App& app, GripSessionArgs& a) {
  CLI::App* sub = app.add_subcommand("grip-session", "A grip calibration session with known truth: 12 isometric and 6 exercise trials of raw FDP/EDC sEMG "
                                                      "and grip force, session.json for msk-emg session, truth.json");
  sub->add_option("--participant", a.spec.participant, "Participant id")->capture_default_str();
  sub->add_option("--seed", a.spec.seed, "Random seed (the participant's truth is drawn from it)")->capture_default_str();
  sub->add_option("--fatigue", a.spec.fatigue, "Drop of the sEMG spectrum from the first to the last trial (0.1: 10 %)")
      ->check(CLI::Range(0.0, 0.5))
      ->capture_default_str();
  sub->add_option("--outliers", a.spec.outliers, "66/100 % isometric trials whose FDP electrode slips (planted outliers, at most 8)")
      ->check(CLI::Range(0, 8))
      ->capture_default_str();
  sub->add_option("--duration", a.spec.duration, "Seconds per trial")->check(CLI::Range(6.0, 60.0))->capture_default_str();
  sub->add_option("--cue", a.spec.cue, "Visual cue, s into the trial (the relaxed hold before it gives the rest level)")->check(CLI::Range(1.0, 20.0))->capture_default_str();
  sub->add_option("--hold", a.spec.hold, "Seconds of squeeze from the cue")->check(CLI::Range(1.0, 30.0))->capture_default_str();
  sub->add_option("-o,--output", a.output, "Output folder")->required();
  return sub;
}

int RunGripSession(const cli::Tool& tool, const GripSessionArgs& a) {
  if (a.spec.cue + a.spec.hold > a.spec.duration - 0.5) throw std::invalid_argument("--cue + --hold must end at least 0.5 s before --duration");
  const trial::SimulatedGripSession sim = trial::SimulateGripSession(a.spec);
  trial::WriteGripSession(sim, a.output);
  tool.Info(std::to_string(sim.session.trials.size()) + " trials of participant " + a.spec.participant + " (" +
            std::to_string(sim.outlier_trials.size()) + " planted outliers) in " + a.output + "/session.json");
  return cli::kExitOk;
}

CLI::App* AddStudyCommand(CLI::App& app, trial::StudySpec& st) {
  CLI::App* sub = app.add_subcommand("study", "A whole synthetic study with per-participant truth: arm models, grip sessions, Fitts reaches over "
                                                "3 x 3 distances and widths, two-target intent reaches, and study.yaml for workflow/Snakefile");
  sub->add_option("--participants", st.participants, "How many participants")->check(CLI::Range(1, 99))->capture_default_str();
  sub->add_option("--seed", st.seed, "Random seed (every participant's truth and every trial's noise)")->capture_default_str();
  sub->add_option("--repetitions", st.repetitions, "Fitts reaches per distance and width")->check(CLI::Range(1, 20))->capture_default_str();
  sub->add_option("--distances", st.distances, "Fitts distances, m")->delimiter(',')->check(CLI::Range(0.01, 0.5))->capture_default_str();
  sub->add_option("--fitts-direction", st.fitts_direction, "Direction of the Fitts reaches, deg from the robot's +x")->capture_default_str();
  sub->add_option("--widths", st.widths, "Fitts widths, m")->delimiter(',')->check(CLI::Range(0.001, 0.2))->capture_default_str();
  sub->add_option("--intent-reaches", st.intent_reaches, "Reaches per intent target (the last of each is the test reach)")
      ->check(CLI::Range(2, 50))
      ->capture_default_str();
  sub->add_option("--marker-noise", st.marker_noise, "Marker noise, m")->check(CLI::Range(0.0, 0.05))->capture_default_str();
  sub->add_option("--mobl", st.mobl_model, "MoBL-ARMS 4.1 (.osim) the participants' arms are made from")->required()->check(CLI::ExistingFile);
  sub->add_option("--robot", st.robot_model, "Robot URDF")->required()->check(CLI::ExistingFile);
  sub->add_option("--handle", st.handle, "Handle description (.json)")->required()->check(CLI::ExistingFile);
  sub->add_option("-o,--output", st.output, "Study folder (study.yaml and one folder per participant)")->required();
  return sub;
}

int RunStudy(const cli::Tool& tool, const trial::StudySpec& st) {
  const long trials = static_cast<long>(st.participants) *
                      static_cast<long>(st.distances.size() * st.widths.size() * static_cast<std::size_t>(st.repetitions) +
                                        st.intent_directions.size() * static_cast<std::size_t>(st.intent_reaches));
  cli::Progress progress(tool.show_progress(), "phri-sim study", trials);
  const std::string summary = trial::SimulateStudy(st, [&](int done, int) { progress.Update(done); });
  progress.Finish();
  tool.Info(summary);
  return cli::kExitOk;
}
