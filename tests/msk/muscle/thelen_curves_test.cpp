// Thelen 2003 curves: the defining values of the paper's equations, on arm26's TRIlong.

#include "msk/muscle/thelen_curves.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "msk/io/osim_file.hpp"
#include "support/paths.hpp"

TEST_CASE("thelen curves: arm26's parameters are read, and the curves pass through their defining points") {
  const msk::Model m = msk::ReadOsim(test::ProjectPath("models/arm26/arm26.osim"));
  const msk::ThelenParameters p = msk::ThelenParametersFrom(m.muscles[m.GetMuscle("TRIlong")]);
  CHECK(p.tendon_strain == Approx(0.033));
  CHECK(p.shape_active == Approx(0.5));
  CHECK(p.af == Approx(0.3));
  CHECK(p.flen == Approx(1.8));
  // Active: 1 at optimal length, 1/2 at l̃ = 1 ± √(γ ln 2).
  CHECK(msk::ThelenActiveForceLength(p, 1.0) == 1.0);
  CHECK(msk::ThelenActiveForceLength(p, 1 + std::sqrt(p.shape_active * std::log(2.0))) == Approx(0.5).epsilon(1e-14));
  // Passive: 0 at optimal length, 1 at strain ε0M.
  CHECK(msk::ThelenPassiveForceLength(p, 1.0) == Approx(0).margin(1e-15));
  CHECK(msk::ThelenPassiveForceLength(p, 1 + p.muscle_strain) == Approx(1).epsilon(1e-14));
  CHECK(msk::ThelenPassiveForceLength(p, 0.8) == 0.0);  // a slack fibre does not push
  // Tendon: the toe and the linear region meet with the same value and (to the paper's 4 digits) slope; ~1 at ε0T.
  const double e_toe = 0.609 * p.tendon_strain, h = 1e-9;
  CHECK(msk::ThelenTendonForce(p, e_toe) == Approx(0.33));
  const double slope_toe = (msk::ThelenTendonForce(p, e_toe) - msk::ThelenTendonForce(p, e_toe - h)) / h;
  CHECK(slope_toe == Approx(1.712 / p.tendon_strain).epsilon(1e-3));
  CHECK(msk::ThelenTendonForce(p, p.tendon_strain) == Approx(1.0).epsilon(1e-3));
  CHECK(msk::ThelenTendonForce(p, -0.01) == 0);
  // Force-velocity: 0 at −v_max, 1 isometric, F_len as ṽ → ∞, continuous slope (1 + 1/A_f) at 0 from the left.
  CHECK(msk::ThelenForceVelocity(p, -1.0) == 0);
  CHECK(msk::ThelenForceVelocity(p, 0.0) == 1.0);
  CHECK(msk::ThelenForceVelocity(p, 1e9) == Approx(p.flen).epsilon(1e-6));
  CHECK((msk::ThelenForceVelocity(p, 0) - msk::ThelenForceVelocity(p, -h)) / h == Approx(1 + 1 / p.af).epsilon(1e-5));
  // Eq 6 itself: the velocity the paper's formula gives for the force we return.
  for (double v : {-0.8, -0.3, -0.05}) {
    const double F = msk::ThelenForceVelocity(p, v);
    CHECK((F - 1) / (1 + F / p.af) == Approx(v).epsilon(1e-12));
  }
  for (double v : {0.05, 0.4, 2.0}) {
    const double F = msk::ThelenForceVelocity(p, v);
    CHECK((F - 1) / ((2 + 2 / p.af) * (p.flen - F) / (p.flen - 1)) == Approx(v).epsilon(1e-12));
  }
}
