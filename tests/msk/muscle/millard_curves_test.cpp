// Millard 2012 curves against OpenSim 4.6 (tests/reference/opensim-4.6/mobl/millard_curves.csv,
// BIClong's curve parameters, shared by all 50 MoBL-ARMS muscles) and their own properties.

#include "msk/muscle/millard_curves.hpp"

#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "msk/io/osim_file.hpp"
#include "support/paths.hpp"
#include "support/worst.hpp"

namespace {

const msk::Muscle& Biclong() {
  static const msk::Model m = msk::ReadOsim(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"));
  for (const auto& mu : m.muscles)
    if (mu.name == "BIClong") return mu;
  FAIL("no BIClong");
  return m.muscles[0];
}

struct CurveRow {
  std::string curve;
  double x, y, dydx;
};

std::vector<CurveRow> Reference() {
  std::ifstream f(test::ReferencePath("reference/opensim-4.6/mobl/millard_curves.csv"));
  std::string line;
  std::getline(f, line);
  std::vector<CurveRow> rows;
  while (std::getline(f, line)) {
    std::stringstream s(line);
    CurveRow r;
    std::string cell;
    std::getline(s, r.curve, ',');
    std::getline(s, cell, ',');
    r.x = std::stod(cell);
    std::getline(s, cell, ',');
    r.y = std::stod(cell);
    std::getline(s, cell, ',');
    r.dydx = std::stod(cell);
    rows.push_back(r);
  }
  return rows;
}

msk::SmoothCurve Curve(const std::string& name) {
  const msk::MillardCurveProperties& c = Biclong().millard_curves;
  if (name == "ActiveForceLengthCurve") return msk::ActiveForceLengthCurve(msk::ActiveForceLengthFrom(c.active_force_length));
  if (name == "ForceVelocityCurve") return msk::ForceVelocityCurve(msk::ForceVelocityFrom(c.force_velocity));
  if (name == "FiberForceLengthCurve") return msk::FiberForceLengthCurve(msk::FiberForceLengthFrom(c.fiber_force_length));
  return msk::TendonForceLengthCurve(msk::TendonForceLengthFrom(c.tendon_force_length));
}

// A curve element's properties as a file would set them.
template <class K>
msk::PropertySet<K> Set(std::initializer_list<std::pair<K, double>> values) {
  msk::PropertySet<K> s;
  s.present = true;
  for (const auto& [k, v] : values) s[k] = v;
  return s;
}

}  // namespace

TEST_CASE("millard curves: values and slopes equal OpenSim 4.6 within 1e-6 on all four curves") {
  const auto rows = Reference();
  REQUIRE(rows.size() == 800);
  std::map<std::string, std::pair<double, double>> worst;
  for (const CurveRow& r : rows) {
    const msk::SmoothCurve c = Curve(r.curve);
    auto& w = worst[r.curve];
    w.first = test::Worst(w.first, std::abs(c.Value(r.x) - r.y));
    w.second = test::Worst(w.second, std::abs(c.Derivative(r.x) - r.dydx) / std::max(1.0, std::abs(r.dydx)));
  }
  REQUIRE(worst.size() == 4);
  for (const auto& [name, w] : worst) {
    INFO(name << ": value " << w.first << ", slope " << w.second);
    CHECK(w.first < 1e-6);
    CHECK(w.second < 1e-6);
  }
}

TEST_CASE("millard curves: C2 across segment joins, monotone where they should be, and the inverse undoes force-velocity") {
  const msk::MillardCurveProperties& c = Biclong().millard_curves;
  for (const std::string name : {"ActiveForceLengthCurve", "ForceVelocityCurve", "FiberForceLengthCurve", "TendonForceLengthCurve"}) {
    INFO(name);
    const msk::SmoothCurve curve = Curve(name);
    const double h = 1e-7;
    for (const auto& seg : curve.segments()) {
      const double x = seg.x[5];
      CHECK(std::abs(curve.Value(x + h) - curve.Value(x - h)) < 1e-5);
      CHECK(std::abs(curve.Derivative(x + h) - curve.Derivative(x - h)) < 1e-4 * std::max(1.0, std::abs(curve.Derivative(x))));
    }
    // Derivative equals finite differences of the value; second derivative of the slope.
    for (double t = 0.05; t < 1; t += 0.1) {
      const double x = curve.x_min() + t * (curve.x_max() - curve.x_min()), e = 1e-6;
      CHECK(curve.Derivative(x) == Approx((curve.Value(x + e) - curve.Value(x - e)) / (2 * e)).epsilon(1e-5).margin(1e-6));
      CHECK(curve.SecondDerivative(x) == Approx((curve.Derivative(x + e) - curve.Derivative(x - e)) / (2 * e)).epsilon(1e-4).margin(1e-3));
    }
  }
  // Force-velocity, passive and tendon curves are monotone; active force-length rises then falls.
  for (const std::string name : {"ForceVelocityCurve", "FiberForceLengthCurve", "TendonForceLengthCurve"}) {
    const msk::SmoothCurve curve = Curve(name);
    double prev = curve.Value(curve.x_min());
    for (int k = 1; k <= 2000; ++k) {
      const double y = curve.Value(curve.x_min() + (curve.x_max() - curve.x_min()) * k / 2000.0);
      CHECK(y >= prev - 1e-15);
      prev = y;
    }
  }
  const msk::SmoothCurve afl = Curve("ActiveForceLengthCurve");
  CHECK(afl.Value(1.0) == Approx(1.0).margin(1e-12));
  CHECK(afl.Derivative(1.0) == Approx(0.0).margin(1e-9));
  // The inverse force-velocity curve needs non-zero end slopes (BIClong's are 0: OpenSim refuses too).
  msk::ForceVelocityParameters fv = msk::ForceVelocityFrom(c.force_velocity);
  CHECK_THROWS_WITH(msk::ForceVelocityInverseCurve(fv), Catch::Contains("no inverse"));
  fv.concentric_slope_at_vmax = 0.1;
  fv.eccentric_slope_at_vmax = 0.1;
  const msk::SmoothCurve f = msk::ForceVelocityCurve(fv), finv = msk::ForceVelocityInverseCurve(fv);
  for (double v = -1; v <= 1; v += 0.05) CHECK(finv.Value(f.Value(v)) == Approx(v).margin(1e-12));
}

TEST_CASE("millard curves: optional properties left empty are derived from the strains as OpenSim does") {
  using F = msk::FiberForceLengthProperty;
  using T = msk::TendonForceLengthProperty;
  // FiberForceLengthCurve: k_iso = 2/(ε₁ − ε₀), k_low = 0.2, curviness 0.75.
  const msk::FiberForceLengthParameters f = msk::FiberForceLengthFrom(Set<F>({{F::kStrainAtZeroForce, 0.1}, {F::kStrainAtOneNormForce, 0.5}}));
  CHECK(f.stiffness_at_one_norm_force == Approx(2.0 / 0.4).epsilon(1e-15));
  CHECK(f.stiffness_at_low_force == 0.2);
  CHECK(f.curviness == 0.75);
  // The derived curve passes through one normalised force at 1 + ε₁.
  CHECK(msk::FiberForceLengthCurve(f).Value(1.5) == Approx(1.0).margin(1e-12));
  // TendonForceLengthCurve: k_iso = 1.375/ε₀, toe end 2/3, curviness 0.5.
  const msk::TendonForceLengthParameters t = msk::TendonForceLengthFrom(Set<T>({{T::kStrainAtOneNormForce, 0.033}}));
  CHECK(t.stiffness_at_one_norm_force == Approx(1.375 / 0.033).epsilon(1e-15));
  CHECK(t.norm_force_at_toe_end == Approx(2.0 / 3.0));
  CHECK(t.curviness == 0.5);
  CHECK(msk::TendonForceLengthCurve(t).Value(1.033) == Approx(1.0).margin(1e-12));
  // Some set and some not is an error in OpenSim too.
  CHECK_THROWS_WITH(msk::TendonForceLengthFrom(Set<T>({{T::kCurviness, 0.4}})), Catch::Contains("must all be set or all be left empty"));
  CHECK_THROWS_WITH(msk::FiberForceLengthFrom(Set<F>({{F::kStiffnessAtLowForce, 0.3}})), Catch::Contains("must all be set or all be left empty"));
}
