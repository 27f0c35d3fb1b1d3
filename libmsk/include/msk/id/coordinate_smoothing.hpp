#pragma once
/// @file
/// Coordinates, speeds and accelerations from sampled coordinates (docs/requirements.md §5), the way OpenSim's
/// InverseDynamicsTool prepares them so that results agree: optionally pad each coordinate by
/// half its length with odd reflection and low-pass it forward and back with a 3rd-order
/// Butterworth IIR filter (its first samples passed through), then interpolate by a natural
/// quintic spline and differentiate the spline.
///
/// The natural quintic interpolating spline (Woltring 1986, GCVSPL with zero error variance)
/// is the C⁴ piecewise quintic through the samples whose 3rd and 4th derivatives vanish at both
/// ends. On each interval it is the quintic Hermite polynomial of the values y, first
/// derivatives v and second derivatives a at its ends; continuity of the 3rd and 4th
/// derivatives at interior knots and the end conditions give a banded linear system in (v, a).

#include <Eigen/Core>
#include <vector>

#include "msk/model/model.hpp"

namespace msk {

/// First and second derivatives at the knots of the natural quintic spline through
/// (t_k, y_k), for every column of y (samples x channels). Needs at least 3 samples and
/// increasing times; throws std::invalid_argument otherwise.
void QuinticSplineDerivatives(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::MatrixXd>& y,
                              Eigen::MatrixXd& dy, Eigen::MatrixXd& d2y);

/// The natural quintic spline through (t_k, y_k) — OpenSim's GCVSplineSet of degree 5 with no
/// smoothing, exact at the knots — at the increasing times x: x.size() x channels. An x outside
/// [t_0, t_n] takes the end piece.
Eigen::MatrixXd QuinticSplineValues(const Eigen::VectorXd& t, const Eigen::MatrixXd& y, const std::vector<double>& x);

/// OpenSim's Signal::LowpassIIR: a 3rd-order Butterworth low-pass by the bilinear transform
/// (pre-warped, ω_a = tan(π f_c T)), applied forward and then backward, the first four samples
/// of each pass copied unfiltered. dt: sample interval (s). A cutoff at or above half the
/// sampling rate is lowered to 0.49 fs, as OpenSim does.
Eigen::VectorXd OpenSimLowpassIir(const Eigen::Ref<const Eigen::VectorXd>& x, double dt, double cutoff_hz);

/// x extended by `pad` samples at both ends by odd reflection about the end values
/// (2 x_0 − x_k, 2 x_{N−1} − x_{N−1−k}), OpenSim's Signal::Pad.
Eigen::VectorXd OddPad(const Eigen::Ref<const Eigen::VectorXd>& x, int pad);

struct SmoothedCoordinates {
  Eigen::VectorXd t;           ///< the frame times: the input's, or the resampled ones (below)
  Eigen::MatrixXd q, u, udot;  ///< samples x channels, at the times t
};

/// Where accelerations come from. OpenSim's InverseDynamicsTool takes the second derivative of
/// the coordinates' spline; its AnalyzeTool (and so StaticOptimization) fits a second spline to
/// the speeds the first one gives and differentiates that — the two differ most near the ends.
enum class AccelerationSource { kCoordinateSpline, kSpeedSpline };

/// The whole preparation: cutoff_hz <= 0 means no filtering. Filtering needs a uniform step;
/// times that are not uniform (beyond 1e-6 of the step, e.g. 60 Hz printed to the millisecond)
/// are resampled first as OpenSim's ID and Analyze tools do: at the padded series' smallest
/// step, by the interpolating quintic spline. The result then has its own frames, those of the
/// resampled grid covering the input's span (t), as OpenSim's output does.
SmoothedCoordinates SmoothCoordinates(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::MatrixXd>& q,
                                      double cutoff_hz, AccelerationSource source = AccelerationSource::kCoordinateSpline);

/// The same preparation with a cutoff per independent coordinate (`cutoffs_hz`, in the order of
/// model.IndependentCoordinates(); <= 0: not filtered), for q (samples x nq) in the model's
/// coordinate order. Coupler-dependent coordinates are not filtered on their own: they follow
/// their couplers from the smoothed independent ones, q_dep = s·f(q_ind), u = J u_ind and
/// u̇ = J u̇_ind + J̇ u_ind (J from CalcCouplerJacobian, J̇ u by a central difference along u),
/// so that the kinematics ID and SO see satisfy the constraints. Locked coordinates keep their
/// first sample's value with zero speed.
SmoothedCoordinates SmoothCoupledCoordinates(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& t,
                                             const Eigen::Ref<const Eigen::MatrixXd>& q, const std::vector<double>& cutoffs_hz,
                                             AccelerationSource source = AccelerationSource::kCoordinateSpline);

}  // namespace msk
