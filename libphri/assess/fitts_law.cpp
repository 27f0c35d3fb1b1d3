#include "phri/assess/fitts_law.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "base/stats/distributions.hpp"

namespace phri {

double IndexOfDifficulty(double D, double W) {
  if (!(D > 0) || !(W > 0)) throw std::invalid_argument("Fitts: distance and width must be positive");
  return std::log2(2 * D / W);
}

FittsFit FitFittsLaw(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& y) {
  const Eigen::Index n = x.size();
  if (y.size() != n || n < 3) throw std::invalid_argument("Fitts: needs at least 3 trials with a time each");
  const double mx = x.mean(), my = y.mean();
  const double sxx = (x.array() - mx).square().sum(), syy = (y.array() - my).square().sum();
  const double sxy = ((x.array() - mx) * (y.array() - my)).sum();
  if (sxx == 0) throw std::invalid_argument("Fitts: all trials have the same index of difficulty");
  FittsFit f;
  f.n = static_cast<int>(n);
  f.b = sxy / sxx;
  f.a = my - f.b * mx;
  const double r = syy > 0 ? std::clamp(sxy / std::sqrt(sxx * syy), -1.0, 1.0) : 1.0;
  f.r2 = r * r;
  const double dof = static_cast<double>(n - 2);
  if (f.r2 >= 1) {
    f.p_slope = 0;
    f.stderr_b = 0;
  } else {
    f.p_slope = base::StudentTTwoSided(r * std::sqrt(dof / (1 - f.r2)), dof);
    f.stderr_b = std::sqrt((1 - f.r2) * syy / sxx / dof);
  }
  return f;
}

OneSampleTTest TTestOneSample(const Eigen::Ref<const Eigen::VectorXd>& x, double mu) {
  OneSampleTTest r;
  r.n = static_cast<int>(x.size());
  if (r.n < 2) throw std::invalid_argument("t-test: needs at least 2 observations");
  const double m = x.mean(), s = std::sqrt((x.array() - m).square().sum() / (r.n - 1));
  r.t = (m - mu) / (s / std::sqrt(static_cast<double>(r.n)));
  r.p = base::StudentTTwoSided(r.t, r.n - 1);
  return r;
}

std::vector<FittsConditionTest> TestFittsConditions(const FittsFit& fit, const Eigen::Ref<const Eigen::VectorXd>& x,
                                                    const Eigen::Ref<const Eigen::VectorXd>& y) {
  std::vector<double> ids(x.data(), x.data() + x.size());
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end(), [](double a, double b) { return std::abs(a - b) < 1e-12; }), ids.end());
  std::vector<FittsConditionTest> out;
  for (double id : ids) {
    std::vector<double> obs;
    for (Eigen::Index i = 0; i < x.size(); ++i)
      if (std::abs(x[i] - id) < 1e-12) obs.push_back(y[i]);
    if (obs.size() < 2) continue;
    FittsConditionTest c;
    c.index_of_difficulty = id;
    c.predicted = fit.a + fit.b * id;
    const Eigen::Map<const Eigen::VectorXd> o(obs.data(), static_cast<Eigen::Index>(obs.size()));
    c.observed_mean = o.mean();
    c.test = TTestOneSample(o, c.predicted);
    out.push_back(c);
  }
  return out;
}

}  // namespace phri
