// pHRIP on trial files against the in-memory evaluation (issue 28): phri-mp evaluate writes
// pHRIP-q's generated trials as robot recordings; phri-mp train/eval on those files must give
// the evaluation's own scores.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "support/paths.hpp"
#include "support/run_tool.hpp"

namespace {

std::vector<std::vector<std::string>> ReadCsv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(test::ReadText(path));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace

TEST_CASE("phri-mp evaluate --write-trials, then train --space joints-planar and eval on the files: pHRIP-q's scores to 1e-9") {
  const std::string dir = test::ScratchDir("phrip_q_files");
  auto r = test::RunTool("phri-mp", "evaluate --tasks two-targets --settings base --seeds 1 --train 10 --test 3 --robot " +
                                        test::ProjectPath("models/sawyer/sawyer.urdf") + " --write-trials " + dir + "/trials -o " + dir + "/eval");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  // pHRIP-q's per-trial scores and the force variance it used, per fraction.
  std::map<std::string, std::vector<std::pair<double, double>>> expected;  // fraction → (rmse, dtw) per test trial
  std::map<std::string, std::string> variance;
  const auto rows = ReadCsv(dir + "/eval/intent_trials.csv");
  REQUIRE(rows.front().size() == 14);
  for (const auto& row : rows)
    if (row[3] == "pHRIP_q") {
      expected[row[4]].push_back({std::stod(row[7]), std::stod(row[8])});
      variance[row[4]] = row[12];
    }
  REQUIRE(expected.size() == 4);
  const std::string run = dir + "/trials/two-targets_base_seed1/";
  std::string train, test;
  for (int k = 0; k < 20; ++k) train += (k ? "," : "") + run + "train/" + (k < 10 ? "00" : "0") + std::to_string(k) + "/trial.json";
  for (int k = 0; k < 6; ++k) test += (k ? "," : "") + run + "test/00" + std::to_string(k) + "/trial.json";
  double worst = 0;
  int compared = 0;
  for (const auto& [fraction, scores] : expected) {
    INFO("fraction " << fraction << ", force variance " << variance[fraction]);
    const std::string model = dir + "/q_" + fraction + ".json", out = dir + "/eval_" + fraction;
    // The evaluation's options: its DMP (30 basis functions), z = 100, no cross-validation.
    r = test::RunTool("phri-mp", "train --space joints-planar --basis 30 --cv-folds 0 --force-variance " + variance[fraction] + " --trials " + train +
                                     " -o " + model);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    r = test::RunTool("phri-mp", "eval --model " + model + " --trials " + test + " --fractions " + fraction + " -o " + out);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    std::vector<std::pair<double, double>> ours;
    for (const auto& row : ReadCsv(out + "/intent_eval_trials.csv"))
      if (row.size() > 2 && row[2] == "pHRIP (force)") ours.push_back({std::stod(row[3]), std::stod(row[4])});
    REQUIRE(ours.size() == scores.size());
    for (size_t k = 0; k < ours.size(); ++k) {
      worst = std::max({worst, std::abs(ours[k].first - scores[k].first), std::abs(ours[k].second - scores[k].second)});
      ++compared;
    }
  }
  INFO("worst difference over " << compared << " trial scores (RMSE and DTW): " << worst << " m");
  CHECK(compared == 24);
  CHECK(worst < 1e-9);
}
