// A downstream project: parses a Storage text with the installed libmsk, places a robot with
// the installed libtrial (which brings libphri), builds a shape with the installed libview,
// filters and interpolates through libbase's numerics by their msk and phri names, and prints a
// value.
#include <cmath>
#include <iostream>
#include <msk/emg/linear_filter.hpp>
#include <msk/io/storage_file.hpp>
#include <phri/align/cubic_spline.hpp>
#include <phri/core/error.hpp>
#include <trial/placement.hpp>
#include <view/shapes.hpp>
int main() {
  const msk::Table t = msk::ParseStorage("x.sto", "x\nendheader\ntime\ta\n0\t41.5\n");
  // 0.25 m along x, no rotation.
  const phri::Transform X = trial::PlacementFromXyzRpy(0.25, 0, 0, 0, 0, 0);
  std::cout << t.values(0, 0) + 2 * X.translation().x() << "\n";
  // Zero-phase low-pass of a constant is the constant; a natural spline through a line is the line.
  const msk::TransferFunction lp = msk::DesignButterworth(4, msk::FilterBand::kLowPass, 1000, 10);
  const Eigen::VectorXd flat = msk::FiltFilt(lp, Eigen::VectorXd::Constant(100, 3.0));
  const phri::NaturalCubicSpline line(Eigen::Vector3d(0, 1, 2), Eigen::Vector3d(0, 2, 4));
  Eigen::RowVectorXd v(1);
  line.Evaluate(1.5, 0, v);
  const bool numerics = std::abs(flat[50] - 3) < 1e-9 && std::abs(v[0] - 3) < 1e-12;
  return t.values(0, 0) == 41.5 && view::UnitBox().indices.size() == 36 && numerics ? 0 : 1;  // a box: 12 triangles
}
