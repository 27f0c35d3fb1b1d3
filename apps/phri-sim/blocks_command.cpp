#include "blocks_command.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "base/io/atomic_file.hpp"
#include "phri/io/urdf_file.hpp"
#include "phri/mp/block_task_evaluation.hpp"

CLI::App* AddBlocksCommand(CLI::App& app, BlocksArgs& a) {
  CLI::App* sub = app.add_subcommand("blocks", "The thesis' §4.8 block task: four configurations, 10 demonstrations each in one pHRIP model, "
                                               "12 trials released after 0.5-1.0 s; eq 4.13's tau and the observed-phase tau side by side; "
                                               "with --robot the robot carries out each continuation (DLS tracking within its limits, 100 Hz)");
  sub->add_option("--seeds", a.seeds, "Seeds 1..K")->check(CLI::Range(1, 100))->capture_default_str();
  sub->add_option("--train", a.train, "Demonstrations per configuration")->check(CLI::Range(2, 100))->capture_default_str();
  sub->add_option("--test", a.test, "Test trials per configuration")->check(CLI::Range(1, 100))->capture_default_str();
  sub->add_option("--force-variance", a.force_variance, "σ² of the forces, N²")->check(CLI::PositiveNumber)->capture_default_str();
  sub->add_option("--pace-spread", a.pace_spread, "The test trials' pace: durations (0.8 s + L / 0.3 m/s)·U(1 - s, 1 + s)")
      ->check(CLI::Range(0.0, 0.6))
      ->capture_default_str();
  sub->add_flag("--infer-goal", a.infer_goal, "Infer the goal too (default: the reference trial supplies it, as in the thesis' protocol)");
  sub->add_option("--learner", a.learner, "DMP weight learner: least-squares, or lai-ratio (the thesis author's code)")
      ->check(CLI::IsMember({"least-squares", "lai-ratio"}))
      ->capture_default_str();
  sub->add_option("--robot", a.robot, "Robot URDF (base .. right_hand): the hand-over is tracked by it")->check(CLI::ExistingFile);
  sub->add_option("--home", a.home, "Robot joint angles at the start, rad")->delimiter(',')->capture_default_str();
  sub->add_option("-o,--output", a.output, "Output folder: block_trials.csv (per trial and rule), block_summary.md")->required();
  return sub;
}

int RunBlocks(const cli::Tool& tool, const BlocksArgs& a) {
  phri::RobotModel robot;
  if (!a.robot.empty()) robot = phri::ReadUrdf(a.robot, "base", "right_hand");
  std::ostringstream csv, md;
  csv << "seed,trial,configuration,rule,release_s,observed,phase,samples,tau,end_x_m,end_y_m,in_zone,collision,success,rmse_m,dtw_m,tracking_error_m,"
         "at_limit\n";
  struct Tally {
    int n = 0, success = 0, zone = 0, collision = 0, diverged = 0;
    std::vector<double> rmse_ok, dtw_ok, rmse_bad, dtw_bad;
  };
  Tally tally[2];
  std::vector<int> lengths;
  std::vector<int> reference;
  for (int seed = 1; seed <= a.seeds; ++seed) {
    phri::BlockTaskOptions o;
    o.seed = static_cast<std::uint64_t>(seed);
    o.train_per_configuration = a.train;
    o.test_per_configuration = a.test;
    o.force_variance = a.force_variance;
    o.reference_goal = !a.infer_goal;
    o.test_pace_spread = a.pace_spread;
    o.phrip.learner = a.learner == "lai-ratio" ? phri::DmpLearner::kLaiRatio : phri::DmpLearner::kLeastSquares;
    if (!a.robot.empty()) {
      o.robot = &robot;
      o.robot_home = Eigen::Map<const Eigen::VectorXd>(a.home.data(), static_cast<Eigen::Index>(a.home.size()));
    }
    const phri::BlockTaskEvaluation e = phri::EvaluateBlockTask(o);
    if (seed == 1) lengths = e.demonstration_lengths, reference = e.reference_lengths;
    for (const phri::BlockTrialResult& r : e.trials) {
      char row[512];
      std::snprintf(row, sizeof row, "%d,%d,%c,%s,%.3f,%d,%.4f,%d,%.5f,%.5f,%.5f,%d,%d,%d,%.5f,%.4f,%.5f,%d\n", seed, r.trial, 'A' + r.configuration,
                    phri::to_string(r.rule), r.release, r.observed, r.phase, r.samples, r.tau, r.end.x(), r.end.y(), r.in_zone, r.collision, r.success,
                    r.rmse, r.dtw, r.tracking_error, r.at_limit);
      csv << row;
      Tally& t = tally[r.rule == phri::TauRule::kReferenceLength ? 0 : 1];
      ++t.n;
      t.success += r.success;
      t.zone += r.in_zone;
      t.collision += r.collision;
      // A generated path that leaves the workspace (1 m) is counted, not averaged into the scores.
      if (!(r.path.cwiseAbs().maxCoeff() <= 1) || !std::isfinite(r.rmse)) {
        ++t.diverged;
        continue;
      }
      (r.success ? t.rmse_ok : t.rmse_bad).push_back(r.rmse);
      (r.success ? t.dtw_ok : t.dtw_bad).push_back(r.dtw);
    }
    tool.Info("seed " + std::to_string(seed) + " done");
  }
  auto stats = [](const std::vector<double>& v, double scale) {
    if (v.empty()) return std::string("–");
    double m = 0, s = 0;
    for (double x : v) m += x / static_cast<double>(v.size());
    for (double x : v) s += (x - m) * (x - m) / std::max<double>(1.0, static_cast<double>(v.size()) - 1);
    char b[64];
    std::snprintf(b, sizeof b, "%.1f (σ² %.2f)", scale * m, scale * scale * s);
    return std::string(b);
  };
  md << "# The §4.8 block task: pHRIP with eq 4.13's τ and with the observed-phase τ\n\n"
     << a.seeds << " seeds × " << 4 * a.test << " releases (0.5–1.0 s into the movement), one model of " << 4 * a.train
     << " demonstrations (lengths " << *std::min_element(lengths.begin(), lengths.end()) << "–" << *std::max_element(lengths.begin(), lengths.end())
     << " samples; the reference trajectories, one per configuration, " << reference[0] << ", " << reference[1] << ", " << reference[2] << ", "
     << reference[3] << "), pHRIP force only, σ² = " << a.force_variance << " N². "
     << (a.robot.empty() ? "The generated continuation is scored as it is." : "The robot tracks each continuation; its executed path is scored.")
     << "\n\n| τ rule | success | in end zone | touched a block | left the workspace | RMSE (mm), successful | DTW (m), successful | RMSE (mm), "
        "unsuccessful | DTW (m), unsuccessful |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (int k = 0; k < 2; ++k) {
    const Tally& t = tally[k];
    md << "| " << (k == 0 ? "eq 4.13 (reference length)" : "observed phase (ours)") << " | " << t.success << "/" << t.n << " | " << t.zone << "/" << t.n
       << " | " << t.collision << "/" << t.n << " | " << t.diverged << "/" << t.n << " | " << stats(t.rmse_ok, 1e3) << " | " << stats(t.dtw_ok, 1) << " | " << stats(t.rmse_bad, 1e3) << " | "
       << stats(t.dtw_bad, 1) << " |\n";
  }
  md << "\nRMSE and DTW: the continuation against the true one (50 resampled points; DTW distance), over the trials that stayed in the "
        "workspace. The thesis (Table 4.5): 7 of 12 successful with eq 4.13, every failure at the end of its trajectory.\n";
  base::WriteTextFilesTogether(a.output, {{"block_trials.csv", csv.str()}, {"block_summary.md", md.str()}});
  tool.Info("success: eq 4.13 " + std::to_string(tally[0].success) + "/" + std::to_string(tally[0].n) + ", observed phase " +
            std::to_string(tally[1].success) + "/" + std::to_string(tally[1].n) + "; wrote " + a.output + "/block_summary.md");
  return cli::kExitOk;
}
