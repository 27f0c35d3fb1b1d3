#include "base/stats/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "base/stats/distributions.hpp"

namespace base {

Correlation Pearson(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& y) {
  const Eigen::Index n = x.size();
  if (y.size() != n) throw std::invalid_argument("correlation: x and y differ in length");
  if (n < 3) throw std::invalid_argument("correlation: needs at least 3 pairs, got " + std::to_string(n));
  const Eigen::ArrayXd dx = x.array() - x.mean(), dy = y.array() - y.mean();
  const double sxx = dx.square().sum(), syy = dy.square().sum();
  if (sxx == 0 || syy == 0) throw std::invalid_argument("correlation: an input is constant");
  Correlation c;
  c.r = std::clamp((dx * dy).sum() / std::sqrt(sxx * syy), -1.0, 1.0);
  const double dof = static_cast<double>(n - 2);
  if (std::abs(c.r) == 1) {
    c.p = 0;
  } else {
    const double t = std::abs(c.r) * std::sqrt(dof / (1 - c.r * c.r));
    c.p = 2 * base::StudentTSurvival(t, dof);
  }
  return c;
}

Eigen::VectorXd Ranks(const Eigen::Ref<const Eigen::VectorXd>& x) {
  const Eigen::Index n = x.size();
  std::vector<Eigen::Index> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return x[a] < x[b]; });
  Eigen::VectorXd r(n);
  for (Eigen::Index i = 0; i < n;) {
    Eigen::Index j = i;
    while (j + 1 < n && x[order[j + 1]] == x[order[i]]) ++j;
    const double rank = 0.5 * static_cast<double>(i + j) + 1;  // average of ranks i+1 … j+1
    for (Eigen::Index k = i; k <= j; ++k) r[order[k]] = rank;
    i = j + 1;
  }
  return r;
}

Correlation Spearman(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("correlation: x and y differ in length");
  return Pearson(Ranks(x), Ranks(y));
}

double Median(std::vector<double> v) {
  const size_t n = v.size();
  if (n == 0) return std::numeric_limits<double>::quiet_NaN();
  std::nth_element(v.begin(), v.begin() + static_cast<long>(n / 2), v.end());
  const double upper = v[n / 2];
  if (n % 2) return upper;
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + static_cast<long>(n / 2)));
}

Anova OneWayAnova(const std::vector<Eigen::VectorXd>& groups) {
  if (groups.size() < 2) throw std::invalid_argument("ANOVA: needs at least 2 groups");
  double total = 0;
  Eigen::Index n = 0;
  for (const auto& g : groups) {
    if (g.size() == 0) throw std::invalid_argument("ANOVA: a group is empty");
    total += g.sum();
    n += g.size();
  }
  const double grand = total / static_cast<double>(n);
  double ss_between = 0, ss_within = 0;
  for (const auto& g : groups) {
    const double m = g.mean();
    ss_between += static_cast<double>(g.size()) * (m - grand) * (m - grand);
    ss_within += (g.array() - m).square().sum();
  }
  Anova a;
  a.df_between = static_cast<int>(groups.size()) - 1;
  a.df_within = static_cast<int>(n) - static_cast<int>(groups.size());
  if (a.df_within < 1) throw std::invalid_argument("ANOVA: needs more observations than groups");
  // As SciPy's f_oneway: no variance within the groups gives F = ∞, p = 0 when their means
  // differ and F = p = NaN when every value is the same (also for NaN input).
  if (!(ss_within > 0) || !std::isfinite(ss_between)) {
    const bool differ = ss_within == 0 && ss_between > 0 && std::isfinite(ss_between);
    a.F = differ ? std::numeric_limits<double>::infinity() : std::numeric_limits<double>::quiet_NaN();
    a.p = differ ? 0 : std::numeric_limits<double>::quiet_NaN();
    return a;
  }
  a.F = (ss_between / a.df_between) / (ss_within / a.df_within);
  a.p = base::FSurvival(a.F, a.df_between, a.df_within);
  return a;
}

}  // namespace base
