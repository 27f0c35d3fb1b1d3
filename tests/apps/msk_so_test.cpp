#include <catch2/catch.hpp>
#include <filesystem>

#include "msk/io/storage_file.hpp"
#include "support/paths.hpp"
#include "support/run_tool.hpp"
#include "support/worst.hpp"

namespace {
const char* kIk = "data/arm26_tutorial/InverseKinematics/arm26_InverseKinematics.mot";
}

TEST_CASE("msk-so: OpenSim's objective on the arm26 tutorial writes OpenSim's files, within 0.01 of its activations") {
  const std::string dir = test::ScratchDir("msk_so_arm26");
  const auto r = test::RunTool("msk-so", "--model " + test::ProjectPath("models/arm26/arm26.osim") + " --coordinates " + test::ReferencePath(kIk) +
                                             " --lowpass 6 --objective opensim --output " + dir);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.err, Catch::Contains("121 frames, 121 solved"));
  const msk::Table ours = msk::ReadStorage(dir + "/arm26_StaticOptimization_activation.sto");
  const msk::Table ref = msk::ReadStorage(test::ReferencePath("reference/opensim-4.6/arm26/SO_physiological/arm26_StaticOptimization_activation.sto"));
  REQUIRE(ours.num_frames() == ref.num_frames());
  double worst = 0;
  for (const std::string m : {"TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA"})
    worst = test::Worst(worst, (ours.values.col(ours.GetColumn(m)) - ref.values.col(ref.GetColumn(m))).cwiseAbs().maxCoeff());
  CHECK(worst < 0.01);
  const msk::Table status = msk::ReadStorage(dir + "/arm26_StaticOptimization_status.sto");
  CHECK(status.values.col(status.GetColumn("converged")).minCoeff() == 1.0);
  CHECK(status.values.col(status.GetColumn("constraint_residual")).maxCoeff() < 1e-6);
  CHECK(test::FileExists(dir + "/arm26_StaticOptimization_force.sto"));
}

TEST_CASE("msk-so: held activations, unsolvable frames with --strict, and bad inputs") {
  const std::string dir = test::ScratchDir("msk_so_bad");
  const std::string model = test::ProjectPath("models/arm26/arm26.osim"), ik = test::ReferencePath(kIk);
  // Every muscle held at zero: nothing balances the elbow torque. Reported per frame; --strict fails.
  test::WriteText(dir + "/zero.sto",
                  "act\nversion=1\nnRows=2\nnColumns=7\ninDegrees=no\nendheader\ntime\tTRIlong\tTRIlat\tTRImed\tBIClong\tBICshort\tBRA\n"
                  "0\t0\t0\t0\t0\t0\t0\n2\t0\t0\t0\t0\t0\t0\n");
  auto r = test::RunTool("msk-so", "--model " + model + " --coordinates " + ik + " --fix-activations " + dir + "/zero.sto --strict -o " + dir + "/out1");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("not solved") && Catch::Contains("--strict: nothing written"));
  CHECK_FALSE(test::FileExists(dir + "/out1/arm26_StaticOptimization_activation.sto"));
  // Without --strict: the same frames reported, the outputs written (status says which), exit 1.
  r = test::RunTool("msk-so", "--model " + model + " --coordinates " + ik + " --fix-activations " + dir + "/zero.sto -o " + dir + "/out1b");
  CHECK(r.exit_code == 1);
  CHECK(r.signal == 0);
  // The per-frame warnings, then one error line, the last: how many frames failed.
  REQUIRE(!r.err.empty());
  const size_t last = r.err.rfind('\n', r.err.size() - 2);
  const std::string last_line = r.err.substr(last == std::string::npos ? 0 : last + 1);
  CHECK_THAT(last_line, Catch::StartsWith("msk-so: error: ") && Catch::Contains(" frames not solved"));
  CHECK(r.err.find(": error: ") == r.err.size() - last_line.size() + std::string("msk-so").size());
  REQUIRE(test::FileExists(dir + "/out1b/arm26_StaticOptimization_status.sto"));
  CHECK(msk::ReadStorage(dir + "/out1b/arm26_StaticOptimization_status.sto").values.col(0).maxCoeff() == 0);
  // Held at 0.2 for BRA only: it stays there and the others balance.
  test::WriteText(dir + "/bra.sto", "act\nversion=1\nnRows=2\nnColumns=2\ninDegrees=no\nendheader\ntime\tBRA\n0\t0.2\n2\t0.2\n");
  r = test::RunTool("msk-so", "--model " + model + " --coordinates " + ik + " --lowpass 6 --fix-activations " + dir + "/bra.sto --strict -o " + dir + "/out2");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::Table act = msk::ReadStorage(dir + "/out2/arm26_StaticOptimization_activation.sto");
  CHECK(act.values.col(act.GetColumn("BRA")).minCoeff() == 0.2);
  CHECK(act.values.col(act.GetColumn("BRA")).maxCoeff() == 0.2);
  // A column that names no muscle: exit 2, file and column named, nothing written.
  test::WriteText(dir + "/bad.sto", "act\nversion=1\nnRows=1\nnColumns=2\ninDegrees=no\nendheader\ntime\tBRAX\n0\t0.2\n");
  r = test::RunTool("msk-so", "--model " + model + " --coordinates " + ik + " --fix-activations " + dir + "/bad.sto -o " + dir + "/out3");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("bad.sto") && Catch::Contains("BRAX"));
  CHECK_FALSE(test::FileExists(dir + "/out3/arm26_StaticOptimization_activation.sto"));
  // Reserves on a coordinate that does not exist.
  r = test::RunTool("msk-so", "--model " + model + " --coordinates " + ik + " --reserves nope=10 -o " + dir + "/out4");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("nope"));
  r = test::RunTool("msk-so", "--help");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("--fix-activations") && Catch::Contains("--objective"));
}

TEST_CASE("msk-so: OpenSim's own StaticOptimization setup file runs as is, and a setup without the analysis is refused") {
  const std::string dir = test::ScratchDir("msk_so_setup");
  const std::string ref = test::ReferencePath("reference/opensim-4.6/arm26/SO_nonphysiological");
  // The layout the setup names: ../inputs/arm26.osim, ../IK/arm26_InverseKinematics.mot, results in ./
  std::filesystem::create_directories(dir + "/inputs");
  std::filesystem::create_directories(dir + "/IK");
  std::filesystem::create_directories(dir + "/run");
  std::filesystem::copy_file(test::ProjectPath("models/arm26/arm26.osim"), dir + "/inputs/arm26.osim");
  std::filesystem::copy_file(test::ReferencePath(kIk), dir + "/IK/arm26_InverseKinematics.mot");
  std::filesystem::copy_file(ref + "/arm26_Setup_StaticOptimization_used.xml", dir + "/run/setup.xml");
  auto r = test::RunTool("msk-so", "--setup " + dir + "/run/setup.xml");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::Table ours = msk::ReadStorage(dir + "/run/arm26_StaticOptimization_activation.sto");
  const msk::Table theirs = msk::ReadStorage(ref + "/arm26_StaticOptimization_activation.sto");
  double worst = 0;
  for (const std::string m : {"TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA"})
    worst = test::Worst(worst, (ours.values.col(ours.GetColumn(m)) - theirs.values.col(theirs.GetColumn(m))).cwiseAbs().maxCoeff());
  CHECK(worst < 0.01);  // use_muscle_physiology false, 6 Hz, exponent 2 all taken from the file
  std::string xml = test::ReadText(dir + "/run/setup.xml");
  xml.replace(xml.find("<StaticOptimization"), 19, "<InducedAccelerat");
  xml.replace(xml.find("</StaticOptimization>"), 21, "</InducedAccelerat>");
  test::WriteText(dir + "/run/bad.xml", xml);
  r = test::RunTool("msk-so", "--setup " + dir + "/run/bad.xml -o " + dir + "/bad");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("bad.xml") && Catch::Contains("StaticOptimization"));
}

TEST_CASE("msk-so: Ipopt (exponent 3) solves quietly: nothing of its own on stdout or stderr") {
  const std::string dir = test::ScratchDir("msk_so_ipopt");
  // Ipopt 3.11 (Debian 12) printed "Tried to set Option: max_wall_time..." on every solver
  // set-up: its time guard is max_cpu_time.
  const auto r = test::RunTool("msk-so", "--model " + test::ProjectPath("models/arm26/arm26.osim") + " --coordinates " + test::ReferencePath(kIk) +
                                             " --exponent 3 --time-range 0.5 0.6 -o " + dir);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.empty());
  CHECK(r.err.find("Tried to set") == std::string::npos);
  const msk::Table status = msk::ReadStorage(dir + "/arm26_StaticOptimization_status.sto");
  REQUIRE(status.num_frames() > 5);
  CHECK(status.values.col(status.GetColumn("ipopt")).minCoeff() == 1.0);
  CHECK(status.values.col(status.GetColumn("converged")).minCoeff() == 1.0);
}
