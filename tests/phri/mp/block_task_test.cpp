// The §4.8 block task (phri/mp/block_task*.hpp): the generator's paths keep clear of the blocks
// and end in their zones; the robot's tracking follows a path; and on three seeds the τ from the
// observed phase carries the continuations to their zones where eq 4.13's τ, taken from the
// reference trajectory's length, does not.
#include <catch2/catch.hpp>
#include <cmath>

#include "phri/io/urdf_file.hpp"
#include "phri/mp/block_task_evaluation.hpp"
#include "phri/robot/kinematics.hpp"
#include "support/paths.hpp"

namespace {

struct Rates {
  int n = 0, success = 0, collision = 0;
};

Rates Tally(const phri::BlockTaskEvaluation& e, phri::TauRule rule, Rates r = {}) {
  for (const phri::BlockTrialResult& t : e.trials)
    if (t.rule == rule) {
      ++r.n;
      r.success += t.success;
      r.collision += t.collision;
    }
  return r;
}

}  // namespace

TEST_CASE("block task: every generated path keeps clear of its configuration's blocks and ends in its zone") {
  const auto configurations = phri::BlockConfigurations();
  REQUIRE(configurations.size() == 4);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> N01(0, 1);
  const phri::HandlePhysics physics;
  std::vector<int> lengths(4, 0);
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 25; ++k) {
      const phri::IntentTrial t = phri::GenerateBlockTrial(configurations, c, physics, rng, N01);
      INFO("configuration " << c << " trial " << k);
      CHECK_FALSE(phri::TouchesBlock(configurations[static_cast<size_t>(c)], t.truth));
      CHECK((t.truth.bottomRows(1).transpose() - configurations[static_cast<size_t>(c)].zone).norm() < 0.02);
      CHECK(t.forces.rows() == t.positions.rows());
      lengths[static_cast<size_t>(c)] += static_cast<int>(t.truth.rows());
    }
  // The blocks make the paths differ in length: C (over the wall) the longest, D the shortest.
  CHECK(lengths[2] > lengths[0]);
  CHECK(lengths[3] < lengths[1]);
  // A block's inside is inside, its edge and beyond are not.
  const phri::Block b{{0.1, 0.2}, {0.03, 0.01}};
  CHECK(b.Contains({0.12, 0.205}));
  CHECK_FALSE(b.Contains({0.131, 0.2}));
}

TEST_CASE("block task: the robot's DLS tracking at 100 Hz follows a smooth planar path within a millimetre") {
  const phri::RobotModel robot = phri::ReadUrdf(test::ProjectPath("models/sawyer/sawyer.urdf"), "base", "right_hand");
  Eigen::VectorXd home(7);
  home << 0, -0.9, 0, 1.8, 0, 0.6, 0;
  phri::RobotWorkspace ws(robot);
  phri::CalcRobotKinematics(robot, ws, home);
  // A quarter circle of 10 cm radius in 1.5 s, minimum-jerk in its angle.
  const int n = 151;
  Eigen::MatrixXd path(n, 2);
  for (int k = 0; k < n; ++k) {
    const double s = k / (n - 1.0), a = M_PI / 2 * s * s * s * (10 - 15 * s + 6 * s * s);
    path.row(k) << 0.1 * std::sin(a), 0.1 * (1 - std::cos(a));
  }
  const phri::TrackedPath t = phri::TrackPlanarPath(robot, home, ws.X_WE.translation(), ws.X_WE.linear(), path, 100);
  CHECK(t.worst_error < 1e-3);
  CHECK_FALSE(t.at_limit);
  // Past a joint's range the robot stops at it and says so.
  phri::RobotModel tight = robot;
  tight.joints[0].lower = -0.01;
  tight.joints[0].upper = 0.01;
  const phri::TrackedPath bound = phri::TrackPlanarPath(tight, home, ws.X_WE.translation(), ws.X_WE.linear(), path, 100);
  CHECK(bound.at_limit);
  CHECK(std::abs(bound.q[0]) <= 0.01 + 1e-15);
}

TEST_CASE("block task, seeds 1-6: the observed-phase τ carries more continuations to their zones than eq 4.13's τ from the reference length") {
  // Same model, same horizon N̂ = v / ρ, same goal: only τ differs. At the demonstrations' own
  // pace spread (±10 %) the reference is a fair guess of the movement's length; at ±30 % it is not.
  struct Run {
    double spread;
    phri::DmpLearner learner;
    Rates thesis, ours;
    double worst_thesis = 0, worst_ours = 0;  // m, the farthest miss of the zone centre
  };
  std::vector<Run> runs{{0.1, phri::DmpLearner::kLeastSquares, {}, {}}, {0.3, phri::DmpLearner::kLeastSquares, {}, {}},
                        {0.3, phri::DmpLearner::kLaiRatio, {}, {}}};
  for (Run& run : runs)
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      phri::BlockTaskOptions o;
      o.seed = seed;
      o.test_pace_spread = run.spread;
      o.phrip.learner = run.learner;
      const phri::BlockTaskEvaluation e = phri::EvaluateBlockTask(o);
      REQUIRE(e.trials.size() == 24);  // 12 releases x 2 rules
      for (const phri::BlockTrialResult& t : e.trials) {
        CHECK(t.release >= 0.5);
        CHECK(t.release <= 1.0);
        const double miss = (t.end - e.configurations[static_cast<size_t>(t.configuration)].zone).norm();
        double& worst = t.rule == phri::TauRule::kReferenceLength ? run.worst_thesis : run.worst_ours;
        worst = std::max(worst, miss);
      }
      run.thesis = Tally(e, phri::TauRule::kReferenceLength, run.thesis);
      run.ours = Tally(e, phri::TauRule::kObservedPhase, run.ours);
    }
  for (const Run& run : runs)
    WARN("spread " << run.spread << (run.learner == phri::DmpLearner::kLaiRatio ? " (ratio learner)" : "") << ": eq 4.13 " << run.thesis.success << "/72, worst miss "
                   << 1e3 * run.worst_thesis << " mm; observed phase " << run.ours.success << "/72, worst miss " << 1e3 * run.worst_ours << " mm");
  // Counts of 72 releases move by a few trials between compilers (GCC 12: the figures below;
  // Clang's build: 26 against 30 of 36 at ±10 % and 17 against 24 at ±30 % on seeds 1-3), so
  // the margins are set on six seeds.
  // ±10 %: measured 55 and 60 of 72.
  CHECK(runs[0].ours.success >= 50);
  CHECK(runs[0].ours.success >= runs[0].thesis.success);
  // ±30 %: measured 31 and 50 (least squares), 31 and 50 (the thesis author's ratio learner):
  // with τ(γ) the phase overshoots or falls short of where the weights were learned, the end
  // veers (misses to 131 mm against 85 mm).
  for (size_t k : {size_t{1}, size_t{2}}) {
    CHECK(runs[k].ours.success >= 40);
    CHECK(runs[k].ours.success >= runs[k].thesis.success + 10);
    CHECK(runs[k].worst_ours < runs[k].worst_thesis);
  }
  CHECK(runs[1].ours.collision <= 4);
}
