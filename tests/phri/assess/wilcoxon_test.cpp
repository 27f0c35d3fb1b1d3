// The Wilcoxon signed-rank test against SciPy's scipy.stats.wilcoxon on the same samples.

#include "phri/assess/wilcoxon.hpp"

#include <catch2/catch.hpp>
#include <fstream>
#include <map>
#include <sstream>

#include "support/paths.hpp"

TEST_CASE("wilcoxon: statistic and two-sided p equal SciPy's (exact, normal approximation, ties)") {
  std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> data;
  std::ifstream f(test::ProjectPath("tests/fixtures/assess/wilcoxon_scipy.csv"));
  REQUIRE(f.good());
  std::string line;
  std::getline(f, line);
  while (std::getline(f, line)) {
    std::stringstream s(line);
    std::string name, i, x, y;
    std::getline(s, name, ',');
    std::getline(s, i, ',');
    std::getline(s, x, ',');
    std::getline(s, y, ',');
    data[name].first.push_back(std::stod(x));
    data[name].second.push_back(std::stod(y));
  }
  std::ifstream g(test::ProjectPath("tests/fixtures/assess/wilcoxon_scipy_result.csv"));
  std::getline(g, line);
  int cases = 0;
  while (std::getline(g, line)) {
    std::stringstream s(line);
    std::string name, stat, p;
    std::getline(s, name, ',');
    std::getline(s, stat, ',');
    std::getline(s, p, ',');
    const auto& [x, y] = data.at(name);
    const phri::WilcoxonResult r =
        phri::WilcoxonSignedRank(Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size())),
                                 Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size())));
    INFO(name << ": ours T " << r.statistic << " p " << r.p_value << (r.exact ? " (exact)" : " (normal)"));
    CHECK(r.statistic == Approx(std::stod(stat)).epsilon(1e-12));
    CHECK(r.p_value == Approx(std::stod(p)).epsilon(1e-9));
    ++cases;
  }
  CHECK(cases == 4);
  // Antisymmetric in its arguments, and identical samples carry no evidence.
  const Eigen::VectorXd a = Eigen::VectorXd::LinSpaced(10, 0, 1), b = a.array() + 0.1;
  CHECK(phri::WilcoxonSignedRank(a, b).p_value == phri::WilcoxonSignedRank(b, a).p_value);
  CHECK(phri::WilcoxonSignedRank(a, a).p_value == 1.0);
}
