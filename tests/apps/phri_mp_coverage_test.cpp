// phri-mp coverage: the posterior band's coverage table from the command line.
#include <catch2/catch.hpp>
#include <sstream>
#include <string>

#include "support/paths.hpp"
#include "support/run_tool.hpp"

TEST_CASE("phri-mp coverage: a row per method with its calibrated variances and a coverage near the band's 95 %") {
  const std::string dir = test::ScratchDir("phri_mp_coverage");
  auto r = test::RunTool("phri-mp", "coverage --train 20 --calibration 10 --test 20 -o " + dir + "/out");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::istringstream csv(test::ReadText(dir + "/out/intent_coverage.csv"));
  std::string line;
  std::getline(csv, line);
  CHECK(line == "method,force_variance,position_variance,coverage,points,band_width_m");
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    REQUIRE(c.size() == 6);
    INFO(line);
    CHECK(std::stod(c[3]) >= 0.85);  // calibrated on 20 trials, measured on 40: 0.944-0.947
    CHECK(std::stod(c[3]) <= 1.0);
    CHECK(std::stoi(c[4]) == 40 * 50 * 2);
    ++rows;
  }
  CHECK(rows == 3);
  CHECK_THAT(test::ReadText(dir + "/out/intent_coverage.md"), Catch::Contains("| pHRIP_F |") && Catch::Contains("| IP |"));
  r = test::RunTool("phri-mp", "coverage --task spiral -o " + dir + "/bad");
  CHECK(r.exit_code != 0);
  CHECK_FALSE(test::FileExists(dir + "/bad/intent_coverage.md"));
}
