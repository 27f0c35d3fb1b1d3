// Millard 2012 static equilibria against OpenSim 4.6's equilibrateMuscles
// (tests/reference/opensim-4.6/mobl/millard_equilibrium.csv: 5 muscles × 5 MTU lengths × 3
// activations, PECM1 with a rigid tendon).

#include <catch2/catch.hpp>
#include <fstream>
#include <map>
#include <sstream>

#include "msk/io/osim_file.hpp"
#include "msk/muscle/millard_muscle.hpp"
#include "support/paths.hpp"
#include "support/worst.hpp"

namespace {

const msk::Model& Mobl() {
  static const msk::Model m = msk::ReadOsim(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"));
  return m;
}

msk::MillardMuscle Muscle(const std::string& name) {
  for (const auto& mu : Mobl().muscles)
    if (mu.name == name) return msk::MillardMuscleFrom(mu);
  FAIL("no muscle " << name);
  return {};
}

std::vector<std::map<std::string, std::string>> Rows() {
  std::ifstream f(test::ReferencePath("reference/opensim-4.6/mobl/millard_equilibrium.csv"));
  std::string line;
  std::getline(f, line);
  std::vector<std::string> header;
  {
    std::stringstream s(line);
    std::string c;
    while (std::getline(s, c, ',')) header.push_back(c);
  }
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(f, line)) {
    std::stringstream s(line);
    std::string c;
    std::map<std::string, std::string> row;
    for (const auto& h : header) {
      std::getline(s, c, ',');
      row[h] = c;
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST_CASE("millard equilibrium: fibre length, pennation, tendon, active and passive force equal OpenSim 4.6 within 1e-4") {
  const auto rows = Rows();
  REQUIRE(rows.size() == 75);
  std::map<std::string, double> worst;
  double worst_residual = 0;
  for (const auto& r : rows) {
    const msk::MillardMuscle m = Muscle(r.at("muscle"));
    CHECK(m.rigid_tendon == (r.at("ignore_tendon_compliance") == "True"));
    const double a = std::stod(r.at("activation"));
    const msk::MuscleState s = msk::SolveStaticEquilibrium(m, std::stod(r.at("mtu_length")), a);
    // Relative error; forces OpenSim leaves at round-off are compared absolutely at 1e-8 F0
    // (it reports a passive force of 2e-6 N on DELT2 from its residual fibre velocity of
    // 2e-8 m/s times the damping; ours is exactly at rest).
    const double F0 = m.max_isometric_force;
    auto rel = [&](const char* col, double ours, bool force) {
      const double ref = std::stod(r.at(col)), d = std::abs(ours - ref);
      const bool tiny = force && std::abs(ref) < 1e-4 * F0 && d <= 1e-8 * F0;
      const double e = tiny ? 0.0 : ref == 0 ? d : d / std::abs(ref);  // α = 0: absolute
      worst[col] = test::Worst(worst[col], e);
    };
    rel("fiber_length", s.fiber_length, false);
    rel("pennation_angle", s.pennation_angle, false);
    rel("tendon_force", s.tendon_force, true);
    rel("active_fiber_force", s.active_fiber_force, true);
    rel("passive_fiber_force", s.passive_fiber_force, true);
    rel("tendon_length", s.tendon_length, false);
    worst_residual = test::Worst(worst_residual, std::abs(s.residual) / m.max_isometric_force);
  }
  for (const auto& [col, w] : worst) {
    INFO(col << ": worst relative difference " << w);
    CHECK(w < 1e-4);
  }
  INFO("worst equilibrium residual " << worst_residual << " F0");
  CHECK(worst_residual < 1e-9);
}

TEST_CASE("millard equilibrium: the residual is below 1e-9 F0 across lengths and activations, and rigid tendons are exact") {
  for (const std::string name : {"BIClong", "TRIlong", "DELT2", "ECRL", "FDPI", "PECM1"}) {
    const msk::MillardMuscle m = Muscle(name);
    const double slack = m.tendon_slack_length, lo = m.optimal_fiber_length;
    for (double f = 0.6; f <= 1.6; f += 0.05)
      for (double a : {0.0, 0.01, 0.3, 1.0}) {
        const double l_mt = slack * 1.01 + f * lo * std::cos(m.pennation_angle_at_optimal);
        const msk::MuscleState s = msk::SolveStaticEquilibrium(m, l_mt, a);
        INFO(name << " l_MT " << l_mt << " a " << a);
        CHECK(std::abs(s.residual) < 1e-9 * m.max_isometric_force);
        CHECK(s.fiber_length >= m.min_fiber_length() * (1 - 1e-12));
        CHECK(s.tendon_length + s.fiber_length * std::cos(s.pennation_angle) == Approx(l_mt).epsilon(1e-12));
        CHECK(s.fiber_length * std::sin(s.pennation_angle) == Approx(m.thickness()).margin(1e-12));
      }
  }
}
