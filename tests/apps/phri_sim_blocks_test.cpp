// phri-sim blocks: the §4.8 task from the command line, with the robot carrying out each
// continuation; the per-trial table agrees with the summary, and a bad flag writes nothing.
#include <catch2/catch.hpp>
#include <sstream>
#include <string>

#include "support/paths.hpp"
#include "support/run_tool.hpp"

TEST_CASE("phri-sim blocks --robot: the table holds 12 releases x 2 rules per seed and the summary counts its successes") {
  const std::string dir = test::ScratchDir("phri_sim_blocks");
  auto r = test::RunTool("phri-sim", "blocks --seeds 2 --robot " + test::ProjectPath("models/sawyer/sawyer.urdf") + " -o " + dir + "/out");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::istringstream csv(test::ReadText(dir + "/out/block_trials.csv"));
  std::string line;
  std::getline(csv, line);
  CHECK(line.find("rule") != std::string::npos);
  int rows = 0, ours = 0, tracked = 0;
  while (std::getline(csv, line)) {
    ++rows;
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    REQUIRE(c.size() == 18);
    if (c[3] == "observed_phase") {
      ours += c[13] == "1";
      tracked += std::stod(c[16]) < 0.01;  // the robot kept within 1 cm of the continuation
    }
  }
  CHECK(rows == 2 * 12 * 2);
  CHECK(tracked >= 18);  // of 24; the rest bound by a joint limit
  const std::string md = test::ReadText(dir + "/out/block_summary.md");
  CHECK_THAT(md, Catch::Contains("| observed phase (ours) | " + std::to_string(ours) + "/24 |"));
  CHECK_THAT(md, Catch::Contains("eq 4.13 (reference length)"));
  r = test::RunTool("phri-sim", "blocks --seeds 0 -o " + dir + "/bad");
  CHECK(r.exit_code != 0);
  CHECK_FALSE(test::FileExists(dir + "/bad/block_summary.md"));
}
