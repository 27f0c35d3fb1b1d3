#pragma once
// phri-mp eval's scoring: a trained pHRIP model over a set of recorded test trials — for every
// observed fraction, the prior mean, IP (trajectory only), pHRIP (force) and pHRIP (force +
// trajectory), each trial's continuation RMSE, DTW distance and endpoint error (trial/intent.hpp),
// and their mean ± std. The tables as phri-mp eval writes them; Python's msk.evaluate_intent_model.

#include <string>
#include <vector>

namespace trial {

struct IntentModelEvaluation {
  std::string trials_csv;  ///< intent_eval_trials.csv: trial, fraction, method, rmse_m, dtw_m, endpoint_error_m
  std::string summary_md;  ///< intent_eval.md: mean ± std per method and fraction (mm)
  int trials = 0;
};

/// Throws phri::ParseError / msk::ParseError naming the file for a bad model or trial.
IntentModelEvaluation EvaluateIntentModel(const std::string& model_path, const std::vector<std::string>& trial_paths,
                                          const std::vector<double>& fractions);

/// Writes both files into `folder` (created), both or neither.
void WriteIntentModelEvaluation(const IntentModelEvaluation& e, const std::string& folder);

}  // namespace trial
