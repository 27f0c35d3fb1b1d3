#include "phri/assess/wilcoxon.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace phri {

WilcoxonResult WilcoxonSignedRank(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("Wilcoxon: the paired samples differ in size");
  std::vector<double> d;
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (x[i] - y[i] != 0) d.push_back(x[i] - y[i]);
  WilcoxonResult r;
  r.n = static_cast<int>(d.size());
  if (r.n == 0) return r;
  // Average ranks of |d|.
  std::vector<int> order(d.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return std::fabs(d[static_cast<size_t>(a)]) < std::fabs(d[static_cast<size_t>(b)]); });
  std::vector<double> rank(d.size());
  double tie_term = 0;  // Σ (t³ − t) over groups of tied |d|
  bool ties = false;
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && std::fabs(d[static_cast<size_t>(order[j + 1])]) == std::fabs(d[static_cast<size_t>(order[i])])) ++j;
    const double avg = 0.5 * (static_cast<double>(i + 1) + static_cast<double>(j + 1));
    for (size_t k = i; k <= j; ++k) rank[static_cast<size_t>(order[k])] = avg;
    const double t = static_cast<double>(j - i + 1);
    if (t > 1) ties = true;
    tie_term += t * t * t - t;
    i = j + 1;
  }
  double w_plus = 0, w_minus = 0;
  for (size_t i = 0; i < d.size(); ++i) (d[i] > 0 ? w_plus : w_minus) += rank[i];
  r.statistic = std::min(w_plus, w_minus);
  const int n = r.n;
  if (n <= 50 && !ties) {
    // Exact: the number of subsets of {1..n} with each rank sum (W+ under H0 is that sum).
    const int max_sum = n * (n + 1) / 2;
    std::vector<double> count(static_cast<size_t>(max_sum) + 1, 0.0);
    count[0] = 1;
    for (int k = 1; k <= n; ++k)
      for (int s = max_sum; s >= k; --s) count[static_cast<size_t>(s)] += count[static_cast<size_t>(s - k)];
    const double total = std::ldexp(1.0, n);
    const int t = static_cast<int>(std::lround(r.statistic));
    double tail = 0;
    for (int s = 0; s <= t; ++s) tail += count[static_cast<size_t>(s)];
    r.p_value = std::min(1.0, 2 * tail / total);
    r.exact = true;
    return r;
  }
  const double nn = n;
  const double mean = nn * (nn + 1) / 4;
  const double var = nn * (nn + 1) * (2 * nn + 1) / 24 - tie_term / 48;
  const double z = (r.statistic - mean) / std::sqrt(var);
  r.p_value = std::min(1.0, std::erfc(std::fabs(z) / std::sqrt(2.0)));  // 2 Φ(−|z|)
  return r;
}

}  // namespace phri
