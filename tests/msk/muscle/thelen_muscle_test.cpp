// Thelen 2003 static equilibrium: residual, and the fibre taking up more of a longer path.

#include "msk/muscle/thelen_muscle.hpp"

#include <catch2/catch.hpp>

#include "msk/io/osim_file.hpp"
#include "support/paths.hpp"

TEST_CASE("thelen: static equilibrium balances tendon and fibre for every arm26 muscle across lengths and activations") {
  const msk::Model model = msk::ReadOsim(test::ProjectPath("models/arm26/arm26.osim"));
  for (const msk::Muscle& m : model.muscles) {
    const msk::ThelenParameters p = msk::ThelenParametersFrom(m);
    for (const double a : {0.0, 0.3, 1.0}) {
      double last = 0;
      for (double s = 0.8; s <= 1.3; s += 0.05) {  // MTU length as a multiple of l_Ts + l_opt
        const double l_mt = s * (p.tendon_slack_length + p.optimal_fiber_length);
        const msk::MuscleState st = msk::SolveStaticEquilibrium(p, l_mt, a);
        INFO(m.name << " a " << a << " l_mt " << l_mt);
        if (!st.at_min_fiber_length) CHECK(std::abs(st.residual) < 1e-9 * p.max_isometric_force);
        CHECK(st.fiber_length * std::cos(st.pennation_angle) + st.tendon_length == Approx(l_mt).epsilon(1e-12));
        CHECK(st.fiber_length >= last);  // monotone in the path length
        last = st.fiber_length;
      }
    }
  }
}
