#pragma once
/// @file
/// C²-continuous curves made of quintic Bézier "corner" segments, the representation of the
/// Millard 2012 muscle curves (Millard, Uchida, Seth & Delp 2013, J Biomech Eng 135(2) 021005,
/// Appendix): each segment joins two points with given slopes; its six control points are the
/// two end points and, doubled, the points a fraction c of the way from each end towards the
/// intersection of the two tangent lines. Outside its domain a curve continues as the straight
/// line of its end slope.

#include <Eigen/Core>
#include <vector>

namespace msk {

/// Six control points of one quintic Bézier segment, x and y.
struct BezierSegment {
  Eigen::Matrix<double, 6, 1> x, y;
};

/// The corner segment from (x0, y0) with slope dydx0 to (x1, y1) with slope dydx1 with
/// curviness c in [0, 1] (already scaled: the control points sit at fraction c towards the
/// tangents' intersection). Throws std::invalid_argument when the tangents do not form a
/// corner (the intersection is farther from either end than the ends from each other).
BezierSegment CornerSegment(double x0, double y0, double dydx0, double x1, double y1, double dydx1, double c);

/// The user-facing curviness k in [0, 1] mapped to the control-point fraction 0.1 + 0.8 k.
double ScaleCurviness(double k);

class SmoothCurve {
 public:
  SmoothCurve() = default;
  /// Segments in order of increasing x; the curve's domain is [x of the first point, x of the
  /// last], with values y0/y1 and slopes dydx0/dydx1 at its ends (used for extrapolation).
  explicit SmoothCurve(std::vector<BezierSegment> segments);

  double Value(double x) const;
  double Derivative(double x) const;
  double SecondDerivative(double x) const;

  double x_min() const { return x0_; }
  double x_max() const { return x1_; }
  const std::vector<BezierSegment>& segments() const { return segments_; }

  /// The same curve with x and y exchanged (the inverse of a monotone curve).
  SmoothCurve Inverse() const;

 private:
  // Segment index and Bézier parameter u of abscissa x (inside the domain).
  void Locate(double x, int& segment, double& u) const;
  std::vector<BezierSegment> segments_;
  double x0_ = 0, x1_ = 0, y0_ = 0, y1_ = 0, dydx0_ = 0, dydx1_ = 0;
};

}  // namespace msk
