// The t and F tail probabilities that libmsk's statistics and libphri's Fitts' law share,
// against their closed forms: Student's t with 1 degree of freedom is the Cauchy distribution,
// P(|T| > t) = 1 − (2/π) atan t; with 2, P(|T| > t) = 1 − t/√(2 + t²); F(2, ν) has
// P(F > f) = (1 + 2f/ν)^(−ν/2).
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "base/stats/distributions.hpp"

TEST_CASE("distributions: Student t and F tails equal their closed forms") {
  double worst = 0;
  for (double t : {0.0, 0.1, 0.5, 1.0, 2.0, 3.7, 10.0, 55.0}) {
    const double cauchy = 1 - 2 / M_PI * std::atan(t), two = 1 - t / std::sqrt(2 + t * t);
    worst = std::max({worst, std::abs(base::StudentTTwoSided(t, 1) - cauchy), std::abs(base::StudentTTwoSided(-t, 2) - two),
                      std::abs(2 * base::StudentTSurvival(t, 1) - cauchy), std::abs(base::StudentTSurvival(-t, 2) - (1 - two / 2))});
    for (double nu : {3.0, 8.0, 40.0}) {
      const double f = t;
      worst = std::max(worst, std::abs(base::FSurvival(f, 2, nu) - std::pow(1 + 2 * f / nu, -nu / 2)));
    }
  }
  INFO("largest difference from the closed forms " << worst);
  CHECK(worst < 1e-13);
  CHECK(std::isnan(base::StudentTTwoSided(std::numeric_limits<double>::quiet_NaN(), 5)));
  CHECK(base::StudentTTwoSided(std::numeric_limits<double>::infinity(), 5) == 0);
  CHECK_THROWS_AS(base::StudentTTwoSided(1, 0), std::invalid_argument);
  CHECK_THROWS_AS(base::RegularizedIncompleteBeta(1, 1, 1.5), std::invalid_argument);
}
