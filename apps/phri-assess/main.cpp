// phri-assess: task-centric assessment (docs/requirements.md §10): Fitts' law over a table of trials, Gaussian
// process regression / Bayesian committee machine predictions, and LWSS scores of paths.

#include "cli/tool.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  cli::Tool tool("phri-assess", "Task-centric assessment: Fitts' law, GP / committee-machine regression, GP classification, LWSS path scores");
  auto& app = tool.app();
  app.require_subcommand(1);
  phri_assess::Inputs in;
  CLI::App* fitts = app.add_subcommand("fitts", "Per-participant Fitts' law fit and per-I_d t-tests");
  auto* fitts_csv = fitts->add_option("--trials", in.trials, "CSV: participant, D, W, and movement_time or start_time and end_time (s)");
  auto* fitts_manifests = fitts->add_option("--manifests", in.manifests,
                                            "Trial manifests (phri-sim's, or a lab's with \"conditions\"): participant, D and W from the "
                                            "conditions, the movement time from the robot log (grip point faster than 2.5 cm/s)")
                              ->delimiter(',');
  fitts_csv->excludes(fitts_manifests);
  fitts->require_option(1, 2);  // one of the two inputs (with -o)
  fitts->add_option("-o,--output", in.output,
                    "Output prefix: <prefix>_fit.csv and <prefix>_ttest.csv (with --manifests also <prefix>_movements.csv and <prefix>_participants.md)")
      ->required();
  CLI::App* gp = app.add_subcommand("gp", "Fit a GP (SE + white noise, hyper-parameters by maximum likelihood) and predict");
  gp->add_option("--train", in.train, "CSV: x1..xd, y (last column the output)")->required();
  gp->add_option("--predict", in.predict, "CSV: x1..xd at which to predict")->required();
  gp->add_option("--members", in.members,
                 "Bayesian committee machine with this many members (1: plain GP); the hyper-parameters come from the first member's rows, "
                 "so no step costs O(N^3)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  gp->add_flag("--online", in.online, "Add the members one by one as the rows arrive (file order), instead of splitting the data at once");
  gp->add_option("--restarts", in.restarts, "Random restarts of the likelihood maximisation")->capture_default_str();
  gp->add_option("-o,--output", in.output, "CSV: inputs, mean, std (of y, noise included), latent_std")->required();
  CLI::App* gpc = app.add_subcommand("gpc", "GP classification (Laplace approximation, one-vs-rest) and class probabilities");
  gpc->add_option("--train", in.train, "CSV: x1..xd, class (last column: 0 … C-1)")->required();
  gpc->add_option("--predict", in.predict, "CSV: x1..xd to classify")->required();
  gpc->add_option("--signal-variance", in.signal_variance, "Kernel signal variance (default: chosen with the length scale by the Laplace evidence)");
  gpc->add_option("--length-scale", in.length_scale, "Kernel length scale (default: chosen by the Laplace evidence)");
  gpc->add_option("--method", in.method, "ovr: one-vs-rest probabilities normalised; softmax: Monte Carlo softmax of the latent posteriors (thesis)")
      ->check(CLI::IsMember({"ovr", "softmax"}))
      ->capture_default_str();
  gpc->add_option("-o,--output", in.output, "CSV: inputs, p0 … p(C-1), class")->required();
  CLI::App* lwss = app.add_subcommand("lwss", "LWSS and RMSE of test paths against a model path, and the buffer score g");
  lwss->add_option("--model", in.model, "Model path (headerless CSV, samples x DoF)")->required();
  lwss->add_option("--paths", in.paths, "Test paths (headerless CSV each)")->required()->expected(1, 10000);
  lwss->add_option("--threshold", in.threshold, "Outlier/novel threshold on g (reported when given)");
  lwss->add_flag("--raw", in.raw, "Score the raw coordinates (default: each path z-normalised per dimension, thesis Appendix C)");
  lwss->add_option("-o,--output", in.output, "CSV: path, lwss, rmse, dtw_distance, longest_run")->required();
  return tool.Run(argc, argv, [&]() {
    tool.Info(fitts->parsed() ? phri_assess::RunFitts(in)
              : gp->parsed()  ? phri_assess::RunGp(in)
              : gpc->parsed() ? phri_assess::RunGpc(in)
                              : phri_assess::RunLwss(in));
    return cli::kExitOk;
  });
}
