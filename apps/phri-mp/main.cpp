// phri-mp: movement primitives (docs/requirements.md §9). `dmp` learns a DMP from one demonstration and rolls it
// out from an observed prefix towards a reference's end point, with the thesis author's
// conventions; the files are headerless CSV matrices (one row per sample, one column per DoF).

#include <filesystem>

#include "cli/tool.hpp"
#include "evaluate_command.hpp"
#include "intent_commands.hpp"
#include "phri/io/matrix_csv.hpp"
#include "phri/mp/dmp.hpp"

int main(int argc, char** argv) {
  cli::Tool tool("phri-mp", "Movement primitives: DMP learning and rollout, pHRIP training and inference on trials, IP vs pHRIP");
  auto& app = tool.app();
  app.require_subcommand(1);
  std::string learn, observation, reference, output, learner = "lai";
  phri::DmpParameters p;
  double D = -1, tau = -1, gen_tau = -1, gen_K = -1, gen_D = -1;
  int length = 0;
  CLI::App* dmp = app.add_subcommand("dmp", "Learn a DMP from a demonstration and roll it out from an observed prefix");
  dmp->add_option("--learn", learn, "Demonstration positions (CSV, samples x DoF)")->required();
  dmp->add_option("--observation", observation, "Observed prefix (CSV, samples x DoF)")->required();
  dmp->add_option("--reference", reference, "Reference trajectory; its last row is the goal (CSV)")->required();
  dmp->add_option("--learner", learner, "Weight learner: lai (per-basis ratio, the author's code) or lstsq (global least squares)")
      ->check(CLI::IsMember({"lai", "lstsq"}))
      ->capture_default_str();
  dmp->add_option("--K", p.K, "Spring constant")->capture_default_str();
  dmp->add_option("--D", D, "Damping at learning (default K/4)");
  dmp->add_option("--alpha", p.alpha, "Phase decay")->capture_default_str();
  dmp->add_option("--basis", p.num_basis, "Number of basis functions")->capture_default_str();
  dmp->add_option("--width", p.width, "Basis width factor")->capture_default_str();
  dmp->add_option("--rate", p.rate, "Samples per second")->capture_default_str();
  dmp->add_option("--tau", tau, "tau at learning (default: the trajectory-length model of the demonstration)");
  dmp->add_option("--generation-tau", gen_tau, "tau of the rollout (default: the model of the rollout length; not inherited)");
  dmp->add_option("--generation-K", gen_K, "K of the rollout (default: the learned K)");
  dmp->add_option("--generation-D", gen_D, "D of the rollout (default: K/4)");
  dmp->add_option("--length", length, "Samples to generate (default: the reference's length)");
  dmp->add_option("-o,--output", output, "Output folder: gen_pos, gen_vel, gen_accel, run_forcing, weights (.csv)")->required();
  EvaluateArgs eval_args;
  CLI::App* evaluate = app.add_subcommand("evaluate", "Compare IP, pHRIP (force) and pHRIP (force + trajectory) on generated handle trials");
  AddEvaluateOptions(*evaluate, eval_args);
  TrainArgs train_args;
  CLI::App* train = app.add_subcommand("train", "Train a pHRIP model on coupled trials (manifests: robot joints + wrench per demonstration)");
  AddTrainOptions(*train, train_args);
  InferArgs infer_args;
  CLI::App* infer = app.add_subcommand("infer", "Infer the rest of a trial's movement from its first part with a pHRIP model");
  AddInferOptions(*infer, infer_args);
  CoverageArgs coverage_args;
  CLI::App* coverage = app.add_subcommand("coverage", "The 95 % posterior band's coverage per method on generated trials, its σ² calibrated");
  AddCoverageOptions(*coverage, coverage_args);
  EvalArgs score_args;
  CLI::App* eval = app.add_subcommand("eval", "Score a pHRIP model on test trials: RMSE and DTW per method and observed fraction");
  AddEvalOptions(*eval, score_args);
  return tool.Run(argc, argv, [&]() -> int {
    if (eval->parsed()) return RunEval(tool, score_args);
    if (coverage->parsed()) return RunCoverage(tool, coverage_args);
    if (evaluate->parsed()) return RunEvaluate(tool, eval_args);
    if (train->parsed()) return RunTrain(tool, train_args);
    if (infer->parsed()) return RunInfer(tool, infer_args);
    if (D >= 0) p.D = D;
    if (tau > 0) p.tau = tau;
    const Eigen::MatrixXd demo = phri::ReadMatrixCsv(learn), obs = phri::ReadMatrixCsv(observation), ref = phri::ReadMatrixCsv(reference);
    if (obs.cols() != demo.cols() || ref.cols() != demo.cols())
      throw std::invalid_argument("the demonstration, observation and reference must have the same number of columns (DoF)");
    const phri::DmpLearned learned = phri::LearnDmp(demo, p, learner == "lai" ? phri::DmpLearner::kLaiRatio : phri::DmpLearner::kLeastSquares);
    phri::DmpRolloutOptions o;
    if (gen_tau > 0) o.tau = gen_tau;
    if (gen_K > 0) o.K = gen_K;
    if (gen_D >= 0) o.D = gen_D;
    const int n = length > 0 ? length : static_cast<int>(ref.rows());
    const phri::DmpRollout r = phri::RolloutDmp(learned, n, obs, ref.row(ref.rows() - 1).transpose(), o);
    std::filesystem::create_directories(output);
    auto out = [&](const char* name) { return (std::filesystem::path(output) / name).string(); };
    phri::WriteMatrixCsv(out("weights.csv"), learned.weights);
    phri::WriteMatrixCsv(out("run_forcing.csv"), r.forcing);
    phri::WriteMatrixCsv(out("gen_accel.csv"), r.acceleration);
    phri::WriteMatrixCsv(out("gen_vel.csv"), r.velocity);
    phri::WriteMatrixCsv(out("gen_pos.csv"), r.position);
    tool.Info("learned " + std::to_string(learned.weights.rows()) + " x " + std::to_string(learned.weights.cols()) + " weights (tau " +
              std::to_string(learned.tau) + "); rolled out " + std::to_string(n) + " samples (tau " + std::to_string(r.tau) + ") into " + output);
    return cli::kExitOk;
  });
}
