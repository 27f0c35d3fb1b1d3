#include "phri/align/dtw.hpp"

#include <catch2/catch.hpp>
#include <cmath>

TEST_CASE("dtw: identical sequences align on the diagonal at distance 0, a slowed copy warps onto it") {
  const int n = 50;
  Eigen::MatrixXd a(n, 2), slow(2 * n, 2);
  for (int i = 0; i < n; ++i) a.row(i) << std::sin(0.1 * i), std::cos(0.07 * i);
  for (int i = 0; i < 2 * n; ++i) slow.row(i) = a.row(i / 2);  // every sample twice
  const phri::DtwResult same = phri::Dtw(a, a);
  CHECK(same.distance == 0);
  REQUIRE(same.path.size() == static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) CHECK(same.path[static_cast<size_t>(i)] == std::make_pair(i, i));
  const phri::DtwResult warped = phri::Dtw(slow, a);
  CHECK(warped.distance == 0);
  for (const auto& [i, j] : warped.path) CHECK(j == i / 2);
  // Open end: the first 20 samples of the slowed copy match the first 10 of a.
  double d = -1;
  const std::vector<int> rho = phri::OpenEndAlignment(slow.topRows(20), a, false, &d);
  CHECK(d == 0);
  REQUIRE(rho.size() == 20);
  for (int i = 0; i < 20; ++i) CHECK(rho[static_cast<size_t>(i)] == i / 2);
  // z-normalisation makes the distance scale-free.
  CHECK(phri::Dtw(3.0 * a.array() + 2.0, a, true).distance == Approx(0).margin(1e-12));
  CHECK_THROWS_WITH(phri::Dtw(a, Eigen::MatrixXd::Zero(5, 3)), Catch::Contains("dimension"));
}
