#pragma once
// phri-mp evaluate: the intent-inference comparison of issue 10 over tasks, generator settings
// and seeds, written as per-trial CSV, cross-validation curves and a Markdown summary that
// checks the pass criteria.

#include <string>
#include <vector>

#include "cli/tool.hpp"
#include "phri/mp/intent_evaluation.hpp"

struct EvaluateArgs {
  std::vector<std::string> tasks{"two-targets", "obstacle"};
  std::vector<std::string> settings{"base", "heavy", "noisy"};
  int seeds = 2;
  double noisy_position = 5e-4;  ///< m
  std::string output;
  int train = -1, test = -1;  ///< per label; -1: the protocol's (45/14 two targets, 15/10 obstacle)
  std::string robot;          ///< URDF for pHRIP-q (joint space); empty: left out
  std::vector<double> home{0, -0.9, 0, 1.8, 0, 0.6, 0};
  std::string write_trials;   ///< folder: pHRIP-q's trials as trial files (with --robot)
};

void AddEvaluateOptions(CLI::App& sub, EvaluateArgs& a);
int RunEvaluate(const cli::Tool& tool, const EvaluateArgs& a);

// phri-mp coverage: the posterior band's coverage table per method (phri::EvaluateBandCoverage).
struct CoverageArgs {
  phri::CoverageOptions options;
  std::string task = "two-targets", output;
};
void AddCoverageOptions(CLI::App& sub, CoverageArgs& a);
int RunCoverage(const cli::Tool& tool, const CoverageArgs& a);
