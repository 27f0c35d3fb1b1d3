#include "phri/mp/intent_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "phri/align/cubic_spline.hpp"
#include "phri/align/dtw.hpp"
#include "phri/align/resample.hpp"
#include "phri/mp/phase_reference.hpp"
#include "phri/robot/kinematics.hpp"

namespace phri {

const char* to_string(IntentMethod m) {
  switch (m) {
    case IntentMethod::kPriorMean: return "prior_mean";
    case IntentMethod::kIp: return "IP";
    case IntentMethod::kPhripForce: return "pHRIP_F";
    case IntentMethod::kPhripForceTrajectory: return "pHRIP_FT";
    case IntentMethod::kPhripJointForce: return "pHRIP_q";
    case IntentMethod::kIpThesisProtocol: return "IP_thesis_protocol";
    case IntentMethod::kPhripForceThesisProtocol: return "pHRIP_F_thesis_protocol";
  }
  return "?";
}

const IntentCell& IntentEvaluation::Cell(IntentMethod m, double fraction) const {
  for (const IntentCell& c : cells)
    if (c.method == m && std::abs(c.fraction - fraction) < 1e-12) return c;
  throw std::invalid_argument("no such method/fraction in the evaluation");
}

namespace {

std::vector<PhripDemonstration> Demos(const std::vector<IntentTrial>& trials) {
  std::vector<PhripDemonstration> d;
  for (const IntentTrial& t : trials) d.push_back({t.positions, t.forces});
  return d;
}

// The phase reference: the training trials' measured paths, time-normalised and averaged.
Eigen::MatrixXd Reference(const std::vector<IntentTrial>& trials) { return PhaseReference(Demos(trials)); }

int Observed(const IntentTrial& t, double fraction) {
  return std::max(3, static_cast<int>(std::lround(fraction * static_cast<double>(t.positions.rows()))));
}

IntentScore Infer(const Phrip& model, const Eigen::MatrixXd& reference, IntentTask task, const IntentTrial& t, double fraction, IntentMethod m,
                  double fvar, double pvar) {
  const int v = Observed(t, fraction);
  const Eigen::MatrixXd pos = t.positions.topRows(v), frc = t.forces.topRows(v);
  PhripInference inf;
  switch (m) {
    case IntentMethod::kPriorMean: inf = model.Infer(pos, frc, reference, PhripObservation::kForceOnly, 1e12); break;
    case IntentMethod::kIp: inf = model.Infer(pos, frc, reference, PhripObservation::kTrajectoryOnly, pvar); break;
    case IntentMethod::kPhripForce: inf = model.Infer(pos, frc, reference, PhripObservation::kForceOnly, fvar); break;
    case IntentMethod::kPhripForceTrajectory: inf = model.Infer(pos, frc, reference, PhripObservation::kForceAndTrajectory, fvar, pvar); break;
    case IntentMethod::kPhripJointForce:
    case IntentMethod::kIpThesisProtocol:
    case IntentMethod::kPhripForceThesisProtocol: throw std::invalid_argument("this method is inferred by its own path");
  }
  return ScoreContinuation(task, t, inf.trajectory, inf.ContinuationStart(), v);
}

}  // namespace

IntentScore ScoreContinuation(IntentTask task, const IntentTrial& t, const Eigen::Ref<const Eigen::MatrixXd>& generated, int from, int observed) {
  IntentScore s;
  s.label = t.label;
  const Eigen::MatrixXd gen = generated.bottomRows(generated.rows() - from);
  const Eigen::MatrixXd truth = t.truth.bottomRows(std::max<Eigen::Index>(t.truth.rows() - observed, 2));
  const Eigen::MatrixXd a = ResampleRows(gen, 50), b = ResampleRows(truth, 50);
  s.rmse = std::sqrt((a - b).rowwise().squaredNorm().mean());
  s.dtw = Dtw(gen, truth).distance;
  s.endpoint_error = (generated.row(generated.rows() - 1) - t.truth.row(t.truth.rows() - 1)).transpose();
  if (task == IntentTask::kObstacle) {
    const Obstacle o;
    double clearance = std::numeric_limits<double>::infinity(), y_at = 0, best_dx = std::numeric_limits<double>::infinity();
    for (Eigen::Index k = 0; k < generated.rows(); ++k) {
      const Eigen::Vector2d p = generated.row(k).transpose();
      if (k >= from) clearance = std::min(clearance, (p - o.centre).norm());
      if (std::abs(p.x() - o.centre.x()) < best_dx) {
        best_dx = std::abs(p.x() - o.centre.x());
        y_at = p.y() - o.centre.y();
      }
    }
    const bool side = t.label == 0 ? y_at > 0 : y_at < 0;
    s.correct_clear = side && clearance > o.radius;
  }
  return s;
}

ErrorEllipse EndpointErrorEllipse(const std::vector<IntentScore>& trials) {
  ErrorEllipse e;
  if (trials.empty()) return e;
  // The horizontal plane's error (the first two scored DoF).
  for (const IntentScore& t : trials) e.mean += t.endpoint_error.head<2>();
  e.mean /= static_cast<double>(trials.size());
  if (trials.size() < 2) return e;
  Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
  for (const IntentScore& t : trials) C += (t.endpoint_error.head<2>() - e.mean) * (t.endpoint_error.head<2>() - e.mean).transpose();
  C /= static_cast<double>(trials.size() - 1);
  // Closed-form eigen-decomposition of the symmetric 2x2 covariance.
  const double m = 0.5 * (C(0, 0) + C(1, 1)), h = 0.5 * (C(0, 0) - C(1, 1)), r = std::hypot(h, C(0, 1));
  const double chi2 = 5.991464547107979;  // χ²₂ at 0.95
  e.major = std::sqrt(chi2 * std::max(m + r, 0.0));
  e.minor = std::sqrt(chi2 * std::max(m - r, 0.0));
  e.angle = 0.5 * std::atan2(2 * C(0, 1), C(0, 0) - C(1, 1));
  return e;
}

IntentEvaluation EvaluateIntent(IntentTask task, const IntentEvaluationOptions& o) {
  std::mt19937_64 rng(o.seed);
  std::vector<IntentTrial> train, test;
  for (int label = 0; label < 2; ++label) {
    auto tr = GenerateIntentTrials(task, label, o.train_per_label, o.physics, rng);
    train.insert(train.end(), tr.begin(), tr.end());
  }
  for (int label = 0; label < 2; ++label) {
    auto te = GenerateIntentTrials(task, label, o.test_per_label, o.physics, rng);
    test.insert(test.end(), te.begin(), te.end());
  }
  PhripOptions po = o.phrip;
  po.dmp.rate = o.physics.rate;
  const Phrip model(Demos(train), po);
  const Eigen::MatrixXd reference = Reference(train);
  // Cross-validation models: fold f holds out every cv_folds-th training trial.
  struct Fold {
    std::unique_ptr<Phrip> model;
    Eigen::MatrixXd reference;
    std::vector<const IntentTrial*> held;
  };
  std::vector<Fold> folds;
  for (int f = 0; f < o.cv_folds; ++f) {
    std::vector<IntentTrial> in;
    Fold fold;
    for (size_t k = 0; k < train.size(); ++k) {
      if (static_cast<int>(k % static_cast<size_t>(o.cv_folds)) == f) fold.held.push_back(&train[k]);
      else in.push_back(train[k]);
    }
    fold.model = std::make_unique<Phrip>(Demos(in), po);
    fold.reference = Reference(in);
    folds.push_back(std::move(fold));
  }
  auto cv = [&](IntentMethod m, double fraction, double fvar, double pvar) {
    double sum = 0;
    int n = 0;
    for (const Fold& fold : folds)
      for (const IntentTrial* t : fold.held) {
        sum += Infer(*fold.model, fold.reference, task, *t, fraction, m, fvar, pvar).rmse;
        ++n;
      }
    return sum / n;
  };
  // pHRIP-q: the same trials as the robot's joint trajectories, measured with joint noise.
  std::unique_ptr<Phrip> joint_model;
  std::vector<IntentTrial> joint_train, joint_test;
  Eigen::MatrixXd grip_reference;
  const bool with_joints = o.robot != nullptr;
  if (with_joints) {
    std::mt19937_64 jrng(o.seed + 1000);
    std::normal_distribution<double> N01(0, 1);
    auto to_joints = [&](const std::vector<IntentTrial>& in, std::vector<IntentTrial>& out_trials) {
      for (const IntentTrial& t : in) {
        IntentTrial j = t;  // keeps forces, label and the planar truth
        j.positions = RobotJointPath(*o.robot, o.robot_home, t.truth);
        for (Eigen::Index k = 0; k < j.positions.rows(); ++k)
          for (Eigen::Index c = 0; c < j.positions.cols(); ++c) j.positions(k, c) += o.physics.position_noise / o.reach * N01(jrng);
        out_trials.push_back(std::move(j));
      }
    };
    to_joints(train, joint_train);
    to_joints(test, joint_test);
    std::vector<PhripDemonstration> demos;
    for (const IntentTrial& t : joint_train) demos.push_back({t.positions, t.forces});
    joint_model = std::make_unique<Phrip>(demos, po);
    // The phase of pHRIP-q: the grip point its measured joint angles give, aligned to the
    // training trials' mean grip path (aligning the joint angles themselves lets the joints that
    // separate the targets outweigh those that carry the reach: docs/intent_evaluation.md).
    std::vector<PhripDemonstration> grip_demos;
    for (const IntentTrial& t : joint_train) grip_demos.push_back({RobotEndpointPath(*o.robot, o.robot_home, t.positions), t.forces});
    grip_reference = PhaseReference(grip_demos);
  }
  auto infer_joint = [&](const IntentTrial& t, double fraction, double fvar) {
    const int v = Observed(t, fraction);
    const std::vector<int> phase = OpenEndAlignment(RobotEndpointPath(*o.robot, o.robot_home, t.positions.topRows(v)), grip_reference);
    const PhripInference inf = joint_model->InferAtPhase(t.positions.topRows(v), t.forces.topRows(v), phase, static_cast<int>(grip_reference.rows()),
                                                         PhripObservation::kForceOnly, fvar);
    return ScoreContinuation(task, t, RobotEndpointPath(*o.robot, o.robot_home, inf.trajectory), inf.ContinuationStart(), v);
  };
  IntentEvaluation out;
  out.task = task;
  if (with_joints) {
    RobotWorkspace ws(*o.robot);
    CalcRobotKinematics(*o.robot, ws, o.robot_home);
    out.joint_origin = ws.X_WE.translation();
  }
  for (const double fraction : o.observed_fractions) {
    // σ² of IP (positions) and of pHRIP (forces) by cross-validation.
    auto choose = [&](IntentMethod m, const std::vector<double>& grid, bool force, IntentCell& cell) {
      double best = std::numeric_limits<double>::infinity(), arg = grid.front();
      for (const double g : grid) {
        const double e = cv(m, fraction, force ? g : 1, force ? 1 : g);
        cell.cv_curve.emplace_back(g, e);
        if (e < best) best = e, arg = g;
      }
      return arg;
    };
    IntentCell prior{IntentMethod::kPriorMean, fraction, 0, 0, {}, {}};
    IntentCell ip{IntentMethod::kIp, fraction, 0, 0, {}, {}};
    IntentCell pf{IntentMethod::kPhripForce, fraction, 0, 0, {}, {}};
    IntentCell pft{IntentMethod::kPhripForceTrajectory, fraction, 0, 0, {}, {}};
    ip.position_variance = choose(IntentMethod::kIp, o.position_variances, false, ip);
    pf.force_variance = choose(IntentMethod::kPhripForce, o.force_variances, true, pf);
    // Force + trajectory gets its own pair by cross-validation: the two observations share one
    // posterior, so each single-modality choice need not be its best. Searched over the grid
    // points next to those choices (3 x 3); the whole 7 x 6 grid costs ten times the
    // evaluation's time.
    {
      auto near = [](const std::vector<double>& grid, double chosen) {
        const auto i = static_cast<long>(std::find(grid.begin(), grid.end(), chosen) - grid.begin());
        std::vector<double> out;
        for (long k = std::max(0L, i - 1); k <= std::min(static_cast<long>(grid.size()) - 1, i + 1); ++k) out.push_back(grid[static_cast<size_t>(k)]);
        return out;
      };
      double best = std::numeric_limits<double>::infinity();
      for (const double fv : near(o.force_variances, pf.force_variance))
        for (const double pv : near(o.position_variances, ip.position_variance)) {
          const double e = cv(IntentMethod::kPhripForceTrajectory, fraction, fv, pv);
          if (e < best) best = e, pft.force_variance = fv, pft.position_variance = pv;
        }
    }
    for (IntentCell* c : {&prior, &ip, &pf, &pft})
      for (const IntentTrial& t : test) c->trials.push_back(Infer(model, reference, task, t, fraction, c->method, c->force_variance, c->position_variance));
    for (IntentCell* c : {&prior, &ip, &pf, &pft}) out.cells.push_back(std::move(*c));
    if (o.thesis_protocol) {
      // A same-target training trial (the first of the label) as the phase reference and its
      // end point as the goal, with the σ² the main protocol chose.
      for (const auto& [m, what] : {std::pair<IntentMethod, PhripObservation>{IntentMethod::kIpThesisProtocol, PhripObservation::kTrajectoryOnly},
                                   {IntentMethod::kPhripForceThesisProtocol, PhripObservation::kForceOnly}}) {
        const double fvar = out.Cell(IntentMethod::kPhripForce, fraction).force_variance, pvar = out.Cell(IntentMethod::kIp, fraction).position_variance;
        IntentCell c{m, fraction, fvar, pvar, {}, {}};
        for (const IntentTrial& t : test) {
          const IntentTrial* ref = nullptr;
          for (const IntentTrial& r : train)
            if (r.label == t.label) {
              ref = &r;
              break;
            }
          const Eigen::VectorXd goal = ref->positions.row(ref->positions.rows() - 1).transpose();
          const int v = Observed(t, fraction);
          const double var = what == PhripObservation::kTrajectoryOnly ? pvar : fvar;
          const PhripInference inf = model.Infer(t.positions.topRows(v), t.forces.topRows(v), ref->positions, what, var, -1, &goal);
          c.trials.push_back(ScoreContinuation(task, t, inf.trajectory, inf.ContinuationStart(), v));
        }
        out.cells.push_back(std::move(c));
      }
    }
    if (with_joints) {
      // σ² of the joint model's forces: the force-only choice (the same force observations).
      IntentCell pq{IntentMethod::kPhripJointForce, fraction, out.Cell(IntentMethod::kPhripForce, fraction).force_variance, 0, {}, {}};
      for (const IntentTrial& t : joint_test) pq.trials.push_back(infer_joint(t, fraction, pq.force_variance));
      out.cells.push_back(std::move(pq));
    }
  }
  out.joint_train = std::move(joint_train);
  out.joint_test = std::move(joint_test);
  return out;
}

BandCoverage MeasureBandCoverage(const Phrip& model, const Eigen::Ref<const Eigen::MatrixXd>& reference, const std::vector<IntentTrial>& trials,
                                 PhripObservation what, double variance, double trajectory_variance, double fraction, int samples, std::uint64_t seed,
                                 double level) {
  BandCoverage c;
  double inside = 0, width = 0;
  for (std::size_t k = 0; k < trials.size(); ++k) {
    const IntentTrial& t = trials[k];
    const int v = std::clamp(static_cast<int>(std::lround(fraction * static_cast<double>(t.positions.rows()))), 3, static_cast<int>(t.positions.rows()) - 2);
    Eigen::MatrixXd cov;
    const PhripInference inf = model.Infer(t.positions.topRows(v), t.forces.topRows(v), reference, what, variance, trajectory_variance, nullptr, &cov);
    const TrajectoryBand band = BandOf(model.SampleTrajectories(inf, cov, t.positions.topRows(v), samples, seed + k), level);
    const int from = inf.ContinuationStart();
    const Eigen::Index rest = band.lower.rows() - from;
    const Eigen::MatrixXd lo = ResampleRows(band.lower.bottomRows(rest), 50), hi = ResampleRows(band.upper.bottomRows(rest), 50);
    const Eigen::MatrixXd truth = ResampleRows(t.truth.bottomRows(t.truth.rows() - v), 50);
    for (Eigen::Index i = 0; i < 50; ++i)
      for (Eigen::Index d = 0; d < truth.cols(); ++d) {
        inside += truth(i, d) >= lo(i, d) && truth(i, d) <= hi(i, d);
        width += hi(i, d) - lo(i, d);
        ++c.points;
      }
  }
  c.coverage = c.points ? inside / c.points : 0;
  c.width = c.points ? width / c.points : 0;
  return c;
}

double CalibrateBandVariance(const Phrip& model, const Eigen::Ref<const Eigen::MatrixXd>& reference, const std::vector<IntentTrial>& calibration,
                             PhripObservation what, const std::vector<double>& grid, double variance, double fraction, int samples, std::uint64_t seed,
                             double level) {
  if (grid.empty()) throw std::invalid_argument("CalibrateBandVariance: an empty grid");
  double best = grid[0], best_gap = INFINITY, best_width = INFINITY;
  for (double g : grid) {
    const bool both = what == PhripObservation::kForceAndTrajectory;
    const BandCoverage c = MeasureBandCoverage(model, reference, calibration, what, both ? variance : g, both ? g : -1, fraction, samples, seed, level);
    const double gap = std::abs(c.coverage - level);
    if (gap < best_gap - 1e-12 || (std::abs(gap - best_gap) <= 1e-12 && c.width < best_width)) best = g, best_gap = gap, best_width = c.width;
  }
  return best;
}

std::vector<CoverageRow> EvaluateBandCoverage(const CoverageOptions& o) {
  std::mt19937_64 rng(o.seed);
  auto trials = [&](int per_label) {
    std::vector<IntentTrial> out;
    for (int label = 0; label < 2; ++label)
      for (IntentTrial& t : GenerateIntentTrials(o.task, label, per_label, o.physics, rng)) out.push_back(std::move(t));
    return out;
  };
  const std::vector<IntentTrial> train = trials(o.train_per_label);
  const std::vector<IntentTrial> calibration = trials(o.calibration_per_label), tests = trials(o.test_per_label);
  PhripOptions po = o.phrip;
  po.dmp.rate = o.physics.rate;
  const Phrip model(Demos(train), po);
  const Eigen::MatrixXd reference = Reference(train);
  std::vector<CoverageRow> rows;
  double force_variance = 1.0;
  for (const auto& [method, what] : {std::pair{IntentMethod::kPhripForce, PhripObservation::kForceOnly},
                                     {IntentMethod::kPhripForceTrajectory, PhripObservation::kForceAndTrajectory},
                                     {IntentMethod::kIp, PhripObservation::kTrajectoryOnly}}) {
    const bool forces_only = what == PhripObservation::kForceOnly, both = what == PhripObservation::kForceAndTrajectory;
    const double v = CalibrateBandVariance(model, reference, calibration, what, forces_only ? o.force_grid : o.position_grid, force_variance, o.fraction,
                                           o.samples, 1);
    if (forces_only) force_variance = v;
    CoverageRow r;
    r.method = method;
    r.force_variance = forces_only || both ? force_variance : 0;
    r.position_variance = forces_only ? 0 : v;
    r.coverage = MeasureBandCoverage(model, reference, tests, what, both ? force_variance : v, both ? v : -1, o.fraction, o.samples, 1000);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace phri
