#pragma once
/// @file
/// The intent-inference comparison of issue 10 (thesis §4.7–4.8, made fair): on generated
/// trials (intent_trials.hpp), Interaction Primitives (trajectory only), pHRIP (force only),
/// pHRIP (force + trajectory) and the prior mean are given the first 10–50 % of a test trial
/// and scored on the continuation they generate.
///
/// Rules: every method uses the same phase reference (the mean of the training trials, time
/// normalised) and infers the goal; each method's observation noise σ² is chosen by
/// cross-validation on the training trials (the error-vs-σ² curve is kept); force + trajectory
/// gets its own pair, cross-validated over the grid points next to the σ² pHRIP and IP chose
/// (3 x 3); only the generated
/// continuation is scored — RMSE after resampling generated and true continuations to 50
/// points, and their DTW distance — and, for the obstacle task, whether it passes on the true
/// side and clear of the obstacle.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "phri/mp/intent_trials.hpp"
#include "phri/mp/phrip.hpp"
#include "phri/robot/robot_model.hpp"

namespace phri {

enum class IntentMethod {
  kPriorMean,
  kIp,
  kPhripForce,
  kPhripForceTrajectory,
  kPhripJointForce,
  // The thesis' protocol, reported for comparison and labelled as such: a training trial to the
  // test trial's own target is the phase reference and supplies the goal.
  kIpThesisProtocol,
  kPhripForceThesisProtocol,
};
const char* to_string(IntentMethod method);

struct IntentEvaluationOptions {
  HandlePhysics physics;
  std::vector<double> observed_fractions{0.1, 0.2, 0.3, 0.5};
  int train_per_label = 45;
  int test_per_label = 14;
  std::uint64_t seed = 1;
  int cv_folds = 3;
  std::vector<double> force_variances{0.01, 0.03, 0.1, 0.3, 1, 3, 10};        ///< N², candidates for σ²
  std::vector<double> position_variances{1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4};  ///< m²
  PhripOptions phrip;
  /// pHRIP-q (joint space, force only) runs when a robot is given: every trial's path is
  /// tracked by the robot's endpoint (damped least squares on position, orientation held) from
  /// `robot_home`, in the horizontal plane through the home endpoint; joint angles are measured
  /// with noise position_noise / `reach` rad; the generated joint trajectory is scored through
  /// the robot's forward kinematics.
  const RobotModel* robot = nullptr;
  Eigen::VectorXd robot_home;
  double reach = 0.7;  ///< m, converts endpoint position noise to joint noise
  bool thesis_protocol = true;  ///< also report IP and pHRIP-F under the thesis' protocol
};

struct IntentScore {
  double rmse = 0;          ///< m
  double dtw = 0;           ///< m (sum of point distances along the warping path)
  bool correct_clear = false;  ///< obstacle task: true side and clear of the obstacle
  int label = 0;
  Eigen::VectorXd endpoint_error = Eigen::VectorXd::Zero(2);  ///< generated end − true end, m (in the scored DoF)
};

/// The endpoint error ellipse of a set of trials: mean error and the semi-axes (m) and
/// orientation (rad, of the major axis) of the region holding 95 % of a Gaussian fitted to the
/// errors, √(χ²₂(0.95) λ_i) along the covariance's eigenvectors.
struct ErrorEllipse {
  Eigen::Vector2d mean{0, 0};
  double major = 0, minor = 0, angle = 0;
};
ErrorEllipse EndpointErrorEllipse(const std::vector<IntentScore>& trials);

struct IntentCell {
  IntentMethod method = IntentMethod::kPriorMean;
  double fraction = 0;
  double force_variance = 0, position_variance = 0;      ///< chosen by cross-validation
  std::vector<std::pair<double, double>> cv_curve;       ///< (σ², mean CV RMSE) of the method's own σ²
  std::vector<IntentScore> trials;                       ///< in test-trial order (paired across methods)
};

struct IntentEvaluation {
  IntentTask task = IntentTask::kTwoTargets;
  std::vector<IntentCell> cells;  ///< every method x fraction
  /// With a robot: pHRIP-q's trials as it saw them (positions = measured joint angles, forces,
  /// label, truth = the planar path relative to the home endpoint), training then test, and
  /// the home endpoint in the robot's world — what `phri-mp evaluate --write-trials` writes as
  /// trial files.
  std::vector<IntentTrial> joint_train, joint_test;
  Eigen::Vector3d joint_origin{0, 0, 0};
  const IntentCell& Cell(IntentMethod m, double fraction) const;
};

/// Runs the whole protocol for one task and generator setting. Deterministic for a seed.
IntentEvaluation EvaluateIntent(IntentTask task, const IntentEvaluationOptions& options);

/// The robot's joint trajectory whose endpoint follows a path (metres, added to the endpoint
/// position at `home`: x, y in the world's horizontal plane, and z if the path has a third
/// column; orientation held), by damped least squares from sample to sample; and the planar
/// endpoint path of a joint trajectory.
Eigen::MatrixXd RobotJointPath(const RobotModel& robot, const Eigen::VectorXd& home, const Eigen::MatrixXd& path);
Eigen::MatrixXd RobotEndpointPath(const RobotModel& robot, const Eigen::VectorXd& home, const Eigen::MatrixXd& joints);

/// How often the central `level` band of `samples` trajectories drawn from p(θ | observation)
/// (Phrip::SampleTrajectories, BandOf) holds a trial's true continuation: both the band and the
/// true path after the observed `fraction` resampled to 50 points as the scores are; coverage is
/// the share of (point, DoF) pairs inside, width the band's mean width (m).
struct BandCoverage {
  double coverage = 0, width = 0;
  int points = 0;
};
BandCoverage MeasureBandCoverage(const Phrip& model, const Eigen::Ref<const Eigen::MatrixXd>& reference, const std::vector<IntentTrial>& trials,
                                 PhripObservation what, double variance, double trajectory_variance, double fraction, int samples, std::uint64_t seed,
                                 double level = 0.95);

/// The calibrated variance: of `grid` (σ² of the forces, or with kForceAndTrajectory of the
/// positions, the forces' held at `variance`), the one whose band coverage on `calibration`
/// trials is nearest `level` (ties: the narrower band). σ² chosen for the mean's accuracy
/// makes bands too narrow (on two targets at 30 %: 85 % coverage at σ² = 1 N²).
double CalibrateBandVariance(const Phrip& model, const Eigen::Ref<const Eigen::MatrixXd>& reference, const std::vector<IntentTrial>& calibration,
                             PhripObservation what, const std::vector<double>& grid, double variance, double fraction, int samples, std::uint64_t seed,
                             double level = 0.95);

/// The coverage table of the posterior's band (docs/intent_evaluation.md, "Posterior samples"):
/// generated trials of `task` — `train_per_label` demonstrations per label for the model,
/// `calibration_per_label` to calibrate each method's σ² (CalibrateBandVariance over the grids
/// below; force + trajectory keeps the forces' calibrated σ² and calibrates the positions'),
/// `test_per_label` on which the coverage is measured — at one observed fraction.
struct CoverageOptions {
  IntentTask task = IntentTask::kTwoTargets;
  HandlePhysics physics;
  std::uint64_t seed = 7;
  int train_per_label = 45, calibration_per_label = 20, test_per_label = 100;
  double fraction = 0.3;
  int samples = 60;  ///< posterior samples per trial
  std::vector<double> force_grid{0.3, 1, 3, 10, 30};             ///< N²
  std::vector<double> position_grid{1e-6, 1e-5, 1e-4, 1e-3, 1e-2};  ///< m²
  PhripOptions phrip = [] {  ///< the defaults but 20 basis functions
    PhripOptions p;
    p.dmp.num_basis = 20;
    return p;
  }();
};
struct CoverageRow {
  IntentMethod method = IntentMethod::kPhripForce;  ///< kPhripForce, kPhripForceTrajectory or kIp
  double force_variance = 0, position_variance = 0;  ///< calibrated (the one a method does not use: 0)
  BandCoverage coverage;                             ///< on the test trials
};
std::vector<CoverageRow> EvaluateBandCoverage(const CoverageOptions& options);

/// Scores one inferred trajectory against a trial (exposed for tests): `generated` is the full
/// rollout, `from` the first generated sample of the continuation, `observed` the number of
/// observed samples of the trial.
IntentScore ScoreContinuation(IntentTask task, const IntentTrial& trial, const Eigen::Ref<const Eigen::MatrixXd>& generated, int from, int observed);

}  // namespace phri
