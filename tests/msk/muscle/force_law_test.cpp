#include "msk/muscle/force_law.hpp"

#include <catch2/catch.hpp>

#include "msk/io/osim_file.hpp"
#include "support/paths.hpp"

TEST_CASE("force laws: ideal is a·F0, the force-length-velocity bound follows a rigid tendon") {
  const msk::Model model = msk::ReadOsim(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"));
  for (const auto& d : model.muscles) {
    if (d.name != "DELT2" && d.name != "ECRL" && d.name != "BIClong") continue;
    const msk::MillardMuscle m = msk::MillardMuscleFrom(d);
    INFO(d.name);
    CHECK(msk::IdealForce(m).Force(0.3) == 0.3 * m.max_isometric_force);
    const double h = m.thickness();
    for (double f : {0.7, 1.0, 1.3}) {
      const double x = f * m.optimal_fiber_length;  // fibre length along the tendon
      const double l_mt = m.tendon_slack_length + x, l = std::sqrt(x * x + h * h), c = x / l;
      // At rest: F0 f_L cos α and F0 f_PE cos α, straight from the curves.
      const msk::MuscleForceCoefficients k = msk::ForceLengthVelocityForce(m, l_mt, 0.0);
      CHECK(k.active == Approx(m.max_isometric_force * m.active_force_length.Value(l / m.optimal_fiber_length) * c).epsilon(1e-14));
      CHECK(k.passive == Approx(m.max_isometric_force * m.fiber_force_length.Value(l / m.optimal_fiber_length) * c).epsilon(1e-14).margin(1e-12));
      // Shortening at half the maximum speed scales the active part by f_V(−0.5 cos α ...).
      const double v_mt = -0.5 * m.optimal_fiber_length * m.max_contraction_velocity;
      const msk::MuscleForceCoefficients s = msk::ForceLengthVelocityForce(m, l_mt, v_mt);
      CHECK(s.active == Approx(k.active * m.force_velocity.Value(-0.5 * c)).epsilon(1e-12));
      CHECK(s.active < k.active);
      CHECK(s.passive == k.passive);
    }
  }
}
