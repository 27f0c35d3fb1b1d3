#pragma once
// phri-sim blocks: the §4.8 Cartesian target-reaching task (four block configurations, one
// pHRIP model, 12 releases per seed) with the two τ rules side by side and, with --robot, the
// hand-over: the robot tracks the inferred continuation with its own controller.

#include <string>
#include <vector>

#include "cli/tool.hpp"

struct BlocksArgs {
  int seeds = 3;
  int train = 10, test = 3;  ///< per configuration
  double force_variance = 1;
  bool infer_goal = false;
  double pace_spread = 0.1;
  std::string learner = "least-squares";
  std::string robot;
  std::vector<double> home{0, -0.9, 0, 1.8, 0, 0.6, 0};
  std::string output;
};

CLI::App* AddBlocksCommand(CLI::App& app, BlocksArgs& a);
int RunBlocks(const cli::Tool& tool, const BlocksArgs& a);
