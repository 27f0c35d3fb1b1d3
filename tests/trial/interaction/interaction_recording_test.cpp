// A robot recording written as a trial and read back (trial/interaction_recording.hpp).
#include <catch2/catch.hpp>
#include <cmath>
#include <regex>

#include "support/paths.hpp"
#include "trial/interaction.hpp"
#include "trial/interaction_recording.hpp"
#include "trial/manifest.hpp"

TEST_CASE("interaction recording: written and read back, the joints, forces and truth are the ones written") {
  const std::string dir = test::ScratchDir("interaction_recording");
  trial::InteractionRecording r;
  r.robot_model = test::ProjectPath("models/sawyer/sawyer.urdf");
  const int n = 60;
  r.time = Eigen::VectorXd::LinSpaced(n, 0.5, 0.5 + (n - 1) / 100.0);
  r.joints.resize(n, 7);
  r.force.resize(n, 3);
  r.truth.resize(n, 3);
  for (int k = 0; k < n; ++k) {
    const double s = k / (n - 1.0);
    r.joints.row(k) << 0.1 * s, -0.9 + 0.2 * s, 0.05, 1.8 - 0.3 * s, 0.02 * s, 0.6, -0.1 * s;
    r.force.row(k) << 3 * std::sin(3 * s), -2 * s, 0.5 * std::cos(5 * s);
    r.truth.row(k) << 0.6 + 0.1 * s, 0.1 * s * s, 0.2;
  }
  trial::WriteInteractionRecording(dir + "/rec", r);
  const trial::TrialInteraction t = trial::ReadTrialInteraction(trial::ReadTrialManifest(dir + "/rec/trial.json"));
  REQUIRE(t.time.size() == n);  // the manifest's movement window keeps every sample
  CHECK((t.time - r.time).cwiseAbs().maxCoeff() == 0);
  CHECK((t.joints - r.joints).cwiseAbs().maxCoeff() == 0);
  CHECK((t.truth - r.truth).cwiseAbs().maxCoeff() == 0);
  CHECK((t.force - r.force).cwiseAbs().maxCoeff() < 1e-12);                // through the sensor frame and back
  CHECK((t.position - t.GripPath(r.joints)).cwiseAbs().maxCoeff() < 1e-15);  // the grip point is the robot's FK
  // A manifest whose movement window holds too few samples is refused, naming the file.
  const std::string json = std::regex_replace(test::ReadText(dir + "/rec/trial.json"), std::regex("\"end_s\": [0-9.eE+-]+"), "\"end_s\": 0.51");
  REQUIRE(json.find("\"end_s\": 0.51") != std::string::npos);
  test::WriteText(dir + "/rec/short.json", json);
  CHECK_THROWS_WITH(trial::ReadTrialInteraction(trial::ReadTrialManifest(dir + "/rec/short.json")), Catch::Contains("movement window"));
}

