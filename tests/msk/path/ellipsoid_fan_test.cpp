// OpenSim's ellipsoid fan and its first-order form (path/internal/ellipsoid_fan.hpp): at chords
// moved as a moment arm's step moves them, the form agrees with the fan taken afresh to second
// order — its error falls a hundredfold when the move falls tenfold — which a wrong derivative,
// or none, would not.

#include <catch2/catch.hpp>
#include <random>

#include "path/internal/ellipsoid_fan.hpp"

namespace {

// The chord a line through c along u cuts through the ellipsoid (c inside): entry point and vector.
void Chord(const Eigen::Vector3d& semi, const Eigen::Vector3d& c, const Eigen::Vector3d& u, Eigen::Vector3d& x1, Eigen::Vector3d& chord) {
  const Eigen::Vector3d D = semi.cwiseProduct(semi).cwiseInverse();
  const double A = u.dot(D.cwiseProduct(u)), B = 2 * c.dot(D.cwiseProduct(u)), C = c.dot(D.cwiseProduct(c)) - 1;
  const double r = std::sqrt(B * B - 4 * A * C);
  x1 = c + ((-B - r) / (2 * A)) * u;
  chord = (r / A) * u;
}

}  // namespace

TEST_CASE("ellipsoid fan: the first-order form agrees with the fan at moved chords, to second order") {
  // Semi-axes in OpenSim's normalized coordinates (their mean is 1).
  const Eigen::Vector3d semis[] = {{1.75, 0.625, 0.625}, {1.2, 1.0, 0.8}, {0.6, 1.2, 1.2}, {1.0, 1.0, 1.0}};
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> unit(-1, 1);
  int fans = 0, valid = 0, compared = 0, quadratic = 0;
  double worst_relative = 0;
  for (const Eigen::Vector3d& semi : semis) {
    for (int k = 0; k < 40; ++k) {
      const Eigen::Vector3d c = 0.6 * semi.cwiseProduct(Eigen::Vector3d(unit(rng), unit(rng), unit(rng))) / std::sqrt(3.0);
      const Eigen::Vector3d u = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
      Eigen::Vector3d x1, chord;
      Chord(semi, c, u, x1, chord);
      const msk::EllipsoidFan fan = msk::internal::OpenSimFan(semi, x1, chord, true);
      ++fans;
      if (!fan.valid) continue;
      ++valid;
      Eigen::Matrix<double, 6, 1> dir;
      for (int i = 0; i < 6; ++i) dir[i] = normal(rng);
      dir.normalize();
      double err[2], change[2];
      for (int s = 0; s < 2; ++s) {
        const double delta = s == 0 ? 1e-4 : 1e-5;  // a step of 1e-6 rad moves a chord by ~1e-5
        const Eigen::Vector3d r1 = x1 + delta * dir.head<3>(), ch = chord + delta * dir.tail<3>();
        const Eigen::Vector3d fresh = msk::internal::OpenSimFan(semi, r1, ch, false).sum;
        err[s] = (msk::internal::FanNear(fan, r1, ch) - fresh).norm();
        change[s] = (fresh - fan.sum).norm();
      }
      // A blade whose Newton iteration ends at another root within the move jumps (by up to 2):
      // no derivative describes that, and the steps' differences see it as before.
      if (change[0] > 0.1 || change[1] > 0.1) continue;
      ++compared;
      worst_relative = std::max(worst_relative, err[1] / change[1]);
      quadratic += err[1] < err[0] / 30 || err[1] < 1e-11;  // second order (or rounding)
    }
  }
  WARN(fans << " fans, " << valid << " with derivatives, " << compared << " compared; worst error / change at 1e-5: " << worst_relative << ", "
            << quadratic << " of " << compared << " errors falling with the move squared");
  // Chords deep inside leave OpenSim's stopped iterations off the surface, where the fan keeps
  // its full evaluation (BladeRate). Derivatives hold for about a third of these random chords,
  // and for 99 % of the fans at the steps on MoBL-ARMS's synthetic motion.
  CHECK(valid >= fans / 4);
  CHECK(compared >= valid * 9 / 10);
  CHECK(worst_relative < 1e-3);
  CHECK(quadratic >= compared * 95 / 100);
}
