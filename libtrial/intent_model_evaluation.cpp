#include "trial/intent_model_evaluation.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "base/core/number_text.hpp"
#include "trial/intent.hpp"
#include "trial/interaction.hpp"
#include "trial/manifest.hpp"
#include "msk/io/atomic_file.hpp"
#include "phri/io/phrip_model_file.hpp"

namespace trial {
namespace {

// A score as computed (17 significant digits).
std::string Exact(double x) { return base::FormatSignificant(x, 17); }

}  // namespace

IntentModelEvaluation EvaluateIntentModel(const std::string& model_path, const std::vector<std::string>& trial_paths,
                                          const std::vector<double>& fractions) {
  const phri::PhripModelFile model = phri::ReadPhripModel(model_path);
  const phri::Phrip built(model.demonstrations, model.options);  // once, for every trial and method
  std::vector<TrialInteraction> trials;
  std::vector<Eigen::MatrixXd> references;  // each trial's phase reference, once for every fraction and method
  for (const auto& path : trial_paths) {
    trials.push_back(ReadTrialInteraction(ReadTrialManifest(path)));
    references.push_back(IntentPhaseReference(model, trials.back()));
  }
  struct Method {
    const char* name;
    phri::PhripObservation what;
  };
  const Method methods[] = {{"IP (trajectory)", phri::PhripObservation::kTrajectoryOnly},
                            {"pHRIP (force)", phri::PhripObservation::kForceOnly},
                            {"pHRIP (force + trajectory)", phri::PhripObservation::kForceAndTrajectory}};
  std::ostringstream csv, md;
  csv << "trial,fraction,method,rmse_m,dtw_m,endpoint_error_m\n";
  md << "# pHRIP on " << trials.size() << " test trials\n\nModel `" << model_path << "` (" << model.demonstrations.size()
     << " demonstrations). Continuation RMSE and DTW distance (mm), mean ± std over the trials.\n\n| method | observed | RMSE (mm) | DTW (mm) |\n|---|---|---|---|\n";
  auto stats = [](const std::vector<double>& v) {
    double m = 0, s = 0;
    for (double x : v) m += x / static_cast<double>(v.size());
    for (double x : v) s += (x - m) * (x - m) / std::max<double>(1.0, static_cast<double>(v.size()) - 1);
    char b[64];
    std::snprintf(b, sizeof b, "%.1f ± %.1f", 1e3 * m, 1e3 * std::sqrt(s));
    return std::string(b);
  };
  for (const double f : fractions) {
    std::vector<double> prior_rmse, prior_dtw;
    for (size_t k = 0; k < trials.size(); ++k) {
      const TrialIntent r = InferTrialIntent(built, model, trials[k], f, phri::PhripObservation::kForceOnly, 0, 1, &references[k]);
      prior_rmse.push_back(r.prior_rmse);
      prior_dtw.push_back(r.prior_dtw);
      csv << trial_paths[k] << "," << f << ",prior mean," << Exact(r.prior_rmse) << "," << Exact(r.prior_dtw) << ",\n";
    }
    md << "| prior mean | " << 100 * f << " % | " << stats(prior_rmse) << " | " << stats(prior_dtw) << " |\n";
    for (const Method& m : methods) {
      std::vector<double> rmse, dtw;
      for (size_t k = 0; k < trials.size(); ++k) {
        const TrialIntent r = InferTrialIntent(built, model, trials[k], f, m.what, 0, 1, &references[k]);
        rmse.push_back(r.rmse);
        dtw.push_back(r.dtw);
        csv << trial_paths[k] << "," << f << "," << m.name << "," << Exact(r.rmse) << "," << Exact(r.dtw) << "," << Exact(r.endpoint_error) << "\n";
      }
      md << "| " << m.name << " | " << 100 * f << " % | " << stats(rmse) << " | " << stats(dtw) << " |\n";
    }
  }
  IntentModelEvaluation e;
  e.trials_csv = csv.str();
  e.summary_md = md.str();
  e.trials = static_cast<int>(trials.size());
  return e;
}

void WriteIntentModelEvaluation(const IntentModelEvaluation& e, const std::string& folder) {
  std::filesystem::create_directories(folder);
  msk::StagedOutputs out;
  out.Stage((std::filesystem::path(folder) / "intent_eval_trials.csv").string(), [&](std::ostream& o) { o << e.trials_csv; });
  out.Stage((std::filesystem::path(folder) / "intent_eval.md").string(), [&](std::ostream& o) { o << e.summary_md; });
  out.Commit();
}

}  // namespace trial
