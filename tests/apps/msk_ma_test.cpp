#include <catch2/catch.hpp>
#include <cmath>

#include "msk/io/storage_file.hpp"
#include "support/paths.hpp"
#include "support/run_tool.hpp"
#include "support/worst.hpp"

TEST_CASE("msk-ma: lengths, moment arms and, with --activation, fibre states in equilibrium (Thelen arm26, Millard MoBL)") {
  const std::string dir = test::ScratchDir("msk_ma");
  struct Case {
    std::string model, motion, muscles, prefix;
  };
  const std::vector<Case> cases = {
      {test::ProjectPath("models/arm26/arm26.osim"), test::ReferencePath("data/arm26_tutorial/InverseKinematics/arm26_InverseKinematics.mot"), "", "arm26"},
      {test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"), test::ReferencePath("reference/opensim-4.6/mobl/synthetic_motion.mot"),
       " --muscles BIClong,ECRB,FDPL,DELT1", "Right"}};
  for (const Case& c : cases) {
    const std::string out = dir + "/" + c.prefix;
    const auto r = test::RunTool("msk-ma", "--model " + c.model + " --coordinates " + c.motion + c.muscles + " --activation 0.4 -o " + out);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const std::string base = out + "/" + c.prefix + "_MuscleAnalysis_";
    const msk::Table L = msk::ReadStorage(base + "Length.sto"), lf = msk::ReadStorage(base + "FiberLength.sto"),
                     pa = msk::ReadStorage(base + "PennationAngle.sto"), tf = msk::ReadStorage(base + "TendonForce.sto"),
                     af = msk::ReadStorage(base + "ActiveFiberForce.sto"), pf = msk::ReadStorage(base + "PassiveFiberForce.sto"),
                     nl = msk::ReadStorage(base + "NormalizedFiberLength.sto");
    REQUIRE(lf.num_frames() == L.num_frames());
    double worst = 0, longest = -1;
    for (int k = 0; k < L.num_frames(); ++k)
      for (int m = 0; m < L.num_columns(); ++m) {
        // The tendon carries what the fibre pulls along it, and the fibre fits inside the path.
        const double along = (af.values(k, m) + pf.values(k, m)) * std::cos(pa.values(k, m));
        worst = test::Worst(worst, std::abs(tf.values(k, m) - along) / std::max(1.0, tf.values(k, m)));
        longest = test::Worst(longest, lf.values(k, m) * std::cos(pa.values(k, m)) - L.values(k, m));
        CHECK(nl.values(k, m) > 0);
        CHECK(af.values(k, m) >= 0);
      }
    INFO(c.prefix << ": worst relative equilibrium residual " << worst);
    CHECK(worst < 1e-9);
    CHECK(longest < 0);
  }
  auto r = test::RunTool("msk-ma", "--model " + cases[0].model + " --coordinates " + cases[0].motion + " --activation 2 -o " + dir + "/bad");
  CHECK(r.exit_code == 2);
  r = test::RunTool("msk-ma", "--model " + cases[0].model + " --coordinates " + cases[0].motion + " --muscles NOPE -o " + dir + "/bad");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("NOPE"));
  CHECK_FALSE(test::FileExists(dir + "/bad/arm26_MuscleAnalysis_Length.sto"));
}

TEST_CASE("msk-ma --opensim-moment-arms: OpenSim's applied moment arms differ from -dL/dq exactly where moving points sit in one body") {
  const std::string dir = test::ScratchDir("msk_ma_opensim");
  const std::string model = test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"), motion = test::ReferencePath("reference/opensim-4.6/mobl/synthetic_motion.mot");
  REQUIRE(test::RunTool("msk-ma", "--model " + model + " --coordinates " + motion + " --muscles APL,BRA -o " + dir + "/plain").exit_code == 0);
  REQUIRE(test::RunTool("msk-ma", "--model " + model + " --coordinates " + motion + " --muscles APL,BRA --opensim-moment-arms -o " + dir + "/os").exit_code == 0);
  const msk::Table a = msk::ReadStorage(dir + "/plain/Right_MuscleAnalysis_MomentArm_flexion.sto"),
                   b = msk::ReadStorage(dir + "/os/Right_MuscleAnalysis_MomentArm_flexion.sto");
  // APL's moving point on the hand shares its body with the next point: OpenSim drops that
  // term (about 2 mm here); BRA has no moving point and no moment arm about the wrist.
  CHECK((a.values.col(a.GetColumn("APL")) - b.values.col(b.GetColumn("APL"))).cwiseAbs().maxCoeff() > 1e-3);
  CHECK((a.values.col(a.GetColumn("BRA")) - b.values.col(b.GetColumn("BRA"))).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("msk-ma --paths: OpenSim's reported lengths, its force path, and geodesics (SUP the long way round)") {
  const std::string dir = test::ScratchDir("msk_ma_paths");
  const std::string model = test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"), motion = test::ReferencePath("reference/opensim-4.6/mobl/synthetic_motion.mot");
  for (const char* c : {"opensim", "opensim-path", "shortest"})
    REQUIRE(test::RunTool("msk-ma", "--model " + model + " --coordinates " + motion + " --muscles SUP --paths " + c + " -o " + dir + "/" + c).exit_code ==
            0);
  const msk::Table os = msk::ReadStorage(dir + "/opensim/Right_MuscleAnalysis_Length.sto"),
                   path = msk::ReadStorage(dir + "/opensim-path/Right_MuscleAnalysis_Length.sto"),
                   geo = msk::ReadStorage(dir + "/shortest/Right_MuscleAnalysis_Length.sto");
  const int sup = os.GetColumn("SUP");
  double sup_path = 0, sup_long = 0;
  for (int k = 0; k < os.num_frames(); ++k) {
    // One wrap: a single pass, so the reported length is the path's own.
    sup_path = test::Worst(sup_path, std::abs(os.values(k, sup) - path.values(k, sup)));
    // The geodesic is never longer than OpenSim's placement of the same wrap.
    CHECK(geo.values(k, sup) <= os.values(k, sup) + 1e-9);
    sup_long = test::Worst(sup_long, os.values(k, sup) - geo.values(k, sup));
  }
  INFO("SUP: reported vs path " << sup_path << " m, OpenSim longer than the geodesic by up to " << sup_long << " m");
  CHECK(sup_path < 1e-12);
  CHECK(sup_long > 0.02);  // OpenSim's long-way turn: 43.5 mm on this motion
  CHECK(test::RunTool("msk-ma", "--model " + model + " --coordinates " + motion + " --paths nope -o " + dir + "/bad").exit_code == 2);
  CHECK_FALSE(test::FileExists(dir + "/bad/Right_MuscleAnalysis_Length.sto"));
}
