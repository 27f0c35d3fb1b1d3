// OpenSim's ScaleTool on the Rajagopal 2016 walking pipeline (opensim-models), against what
// OpenSim 4.6 made of the same setup files (tests/reference/opensim-models/rajagopal2016/
// pipeline_walk/osim46, rajagopal_pipeline.py beside it).

#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <regex>

#include "msk/io/osim_file.hpp"
#include "msk/io/scale_setup_file.hpp"
#include "msk/tool/scale_tool.hpp"
#include "support/model_comparison.hpp"
#include "support/paths.hpp"

namespace {

const std::string kPipeline = "reference/opensim-models/rajagopal2016/pipeline_walk/";

double RelativeGap(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }

}  // namespace

TEST_CASE("msk-scale library: the Rajagopal scaleOnly setup gives OpenSim 4.6's scale set and scaled model") {
  msk::ScaleToolSettings s;
  s.setup_file = test::ReferencePath(kPipeline + "Scale/scale_setup_walk_scaleOnly.xml");
  const msk::ScaleToolRun run = msk::RunScaleTool(s);

  // The scale set: OpenSim writes 6 significant digits, so agreement is to half a unit of the last.
  const std::vector<msk::BodyScale> reference = msk::ReadScaleSet(test::ReferencePath(kPipeline + "osim46/scaleSet_applied_walk.xml"));
  int compared = 0;
  double worst_factor = 0;
  for (const msk::BodyScale& r : reference)
    for (const msk::BodyScale& ours : run.scales)
      if (ours.segment == r.segment) {
        ++compared;
        for (int k = 0; k < 3; ++k) worst_factor = std::max(worst_factor, std::abs(ours.factors[k] - r.factors[k]) / std::abs(r.factors[k]));
      }
  CHECK(compared == run.scaled.num_bodies());  // ground and every body
  CHECK(worst_factor < 5e-6);

  // The scaled model, written by OpenSim with 17 digits: the factors agree to rounding there.
  const msk::Model theirs = msk::ReadOsim(test::ReferencePath(kPipeline + "osim46/subject_scaleOnly_walk.osim"));
  const msk::Model& ours = run.scaled;
  REQUIRE(ours.num_bodies() == theirs.num_bodies());
  double mass = 0, inertia = 0, com = 0, frames = 0, fibre = 0, slack = 0;
  for (size_t b = 1; b < ours.bodies.size(); ++b) {
    const msk::Body &x = ours.bodies[b], &y = theirs.bodies[static_cast<size_t>(theirs.GetBody(x.name))];
    mass = std::max(mass, RelativeGap(x.mass, y.mass));
    inertia = std::max(inertia, (x.inertia - y.inertia).cwiseAbs().maxCoeff() / std::max(1e-3, y.inertia.cwiseAbs().maxCoeff()));
    com = std::max(com, (x.mass_center - y.mass_center).cwiseAbs().maxCoeff());
  }
  for (size_t j = 0; j < ours.joints.size(); ++j) {
    frames = std::max(frames, (ours.joints[j].X_PF.translation() - theirs.joints[j].X_PF.translation()).cwiseAbs().maxCoeff());
    frames = std::max(frames, (ours.joints[j].X_BM.translation() - theirs.joints[j].X_BM.translation()).cwiseAbs().maxCoeff());
  }
  for (const msk::Muscle& m : ours.muscles) {
    const msk::Muscle& t = theirs.muscles[static_cast<size_t>(theirs.GetMuscle(m.name))];
    fibre = std::max(fibre, RelativeGap(m.optimal_fiber_length, t.optimal_fiber_length));
    slack = std::max(slack, RelativeGap(m.tendon_slack_length, t.tendon_slack_length));
  }
  INFO("mass " << mass << " inertia " << inertia << " com " << com << " frames " << frames << " fibre " << fibre << " slack " << slack);
  CHECK(mass < 1e-12);
  CHECK(inertia < 1e-12);
  CHECK(com < 1e-12);
  CHECK(frames < 1e-12);
  CHECK(fibre < 1e-9);
  CHECK(slack < 1e-9);

  // Same markers, bodies and muscle-tendon lengths on random poses.
  const test::ModelGaps g = test::CompareModels(ours, theirs, 5, 3);
  const double marker = g.marker, length = g.length;
  INFO("marker " << marker << " length " << length);
  CHECK(marker < 1e-10);
  CHECK(length < 1e-9);
}
