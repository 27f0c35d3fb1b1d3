#pragma once
#include <cstdint>
// phri-mp train: coupled trials (each a manifest whose robot_joints.sto and wrench.sto are the
// demonstration) → a pHRIP model file. phri-mp infer: a model and the first part of a trial →
// the generated trajectory (.sto) and its score against the trial's own continuation. phri-mp
// eval: a model over a set of test trials → RMSE and DTW per method and observed fraction.

#include <string>
#include <vector>

#include "cli/tool.hpp"
#include "trial/intent_training.hpp"

struct TrainArgs {
  std::vector<std::string> trials;
  trial::IntentTrainingOptions options;  ///< the flags bind to its fields (its defaults are the flags')
  std::string space = "cartesian";       ///< → options.space
  std::string output;
};

struct InferArgs {
  std::string model, trial, method = "force", output;
  double fraction = 0.3;
  int samples = 0;          ///< posterior samples for the band (0: the mean only)
  std::uint64_t seed = 1;
};

struct EvalArgs {
  std::string model, output;
  std::vector<std::string> trials;
  std::vector<double> fractions{0.1, 0.2, 0.3, 0.5};
};

void AddTrainOptions(CLI::App& sub, TrainArgs& a);
void AddEvalOptions(CLI::App& sub, EvalArgs& a);
int RunEval(const cli::Tool& tool, const EvalArgs& a);
int RunTrain(const cli::Tool& tool, const TrainArgs& a);
void AddInferOptions(CLI::App& sub, InferArgs& a);
int RunInfer(const cli::Tool& tool, const InferArgs& a);
