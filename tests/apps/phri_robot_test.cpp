#include <catch2/catch.hpp>

#include "msk/io/csv_file.hpp"
#include "support/paths.hpp"
#include "support/run_tool.hpp"

namespace {
// Largest |ours − reference| over every column the reference has, after checking the layout.
double WorstDifference(const std::string& ours_path, const std::string& ref_path) {
  const msk::CsvTable ours = msk::ReadCsv(ours_path, msk::CsvMissing::kAllowed), ref = msk::ReadCsv(ref_path, msk::CsvMissing::kAllowed);
  REQUIRE(ours.labels == ref.labels);
  REQUIRE(ours.values.rows() == ref.values.rows());
  return (ours.values - ref.values).cwiseAbs().maxCoeff();
}
}  // namespace

TEST_CASE("phri-robot: every Pinocchio case recomputes from the command line in the same layout") {
  const std::string ref = test::ReferencePath("reference/pinocchio-sawyer");
  const std::string dir = test::ScratchDir("phri_robot");
  const std::string common = "--robot " + test::ProjectPath("models/sawyer/sawyer.urdf") + " --joints " + ref + "/q.csv";
  struct Case {
    std::string command, extra, reference;
    double tol;  // the bounds
  };
  const Case cases[] = {{"fk", "", "pose.csv", 1e-9},
                        {"jacobian", "", "jacobian.csv", 1e-9},
                        {"rnea", " --velocities " + ref + "/v.csv --accelerations " + ref + "/a.csv", "rnea_tau.csv", 1e-8},
                        {"gravity", "", "gravity_tau.csv", 1e-8},
                        {"dls", " --xdot " + ref + "/xdot.csv", "dls_qdot.csv", 1e-9}};
  for (const auto& c : cases) {
    INFO(c.command);
    const auto r = test::RunTool("phri-robot", c.command + " " + common + c.extra + " -o " + dir + "/" + c.reference);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(WorstDifference(dir + "/" + c.reference, ref + "/" + c.reference) < c.tol);
  }
}

TEST_CASE("phri-robot: a joint table without a joint's column exits 2 and writes nothing") {
  const std::string dir = test::ScratchDir("phri_robot_bad");
  test::WriteText(dir + "/q.csv", "id,right_j0,right_j1\n0,0,0\n");
  const auto r = test::RunTool("phri-robot", "fk --robot " + test::ProjectPath("models/sawyer/sawyer.urdf") + " --joints " + dir +
                                                 "/q.csv -o " + dir + "/pose.csv");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains(dir + "/q.csv:1: no column 'right_j2'"));
  CHECK_FALSE(test::FileExists(dir + "/pose.csv"));
}
