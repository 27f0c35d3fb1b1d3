#include "phri/align/dtw.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace phri {
namespace {

Eigen::MatrixXd Accumulated(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b) {
  if (a.rows() == 0 || b.rows() == 0) throw std::invalid_argument("DTW: empty sequence");
  if (a.cols() != b.cols()) throw std::invalid_argument("DTW: sequences differ in dimension");
  const Eigen::Index n = a.rows(), m = b.rows();
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd D = Eigen::MatrixXd::Constant(n + 1, m + 1, inf);  // D(0, 0) = 0, borders infinite
  D(0, 0) = 0;
  for (Eigen::Index i = 1; i <= n; ++i)
    for (Eigen::Index j = 1; j <= m; ++j)
      D(i, j) = (a.row(i - 1) - b.row(j - 1)).squaredNorm() + std::min({D(i - 1, j - 1), D(i - 1, j), D(i, j - 1)});
  return D;
}

// Back from (i, j) (1-based in D) to (1, 1), preferring the diagonal on ties.
std::vector<std::pair<int, int>> Backtrack(const Eigen::MatrixXd& D, Eigen::Index i, Eigen::Index j) {
  std::vector<std::pair<int, int>> path;
  while (true) {
    path.emplace_back(static_cast<int>(i - 1), static_cast<int>(j - 1));
    if (i == 1 && j == 1) break;
    const double diag = D(i - 1, j - 1), up = D(i - 1, j), left = D(i, j - 1);
    if (diag <= up && diag <= left) {
      --i;
      --j;
    } else if (up < left) {
      --i;
    } else {
      --j;
    }
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

Eigen::MatrixXd ZNormalise(const Eigen::Ref<const Eigen::MatrixXd>& x) {
  Eigen::MatrixXd z = x.rowwise() - x.colwise().mean();
  for (Eigen::Index c = 0; c < z.cols(); ++c) {
    const double sd = std::sqrt(z.col(c).squaredNorm() / static_cast<double>(std::max<Eigen::Index>(1, z.rows())));
    if (sd > 0) z.col(c) /= sd;
  }
  return z;
}

DtwResult Dtw(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b, bool z) {
  const Eigen::MatrixXd D = z ? Accumulated(ZNormalise(a), ZNormalise(b)) : Accumulated(a, b);
  DtwResult r;
  r.distance = std::sqrt(D(a.rows(), b.rows()));
  r.path = Backtrack(D, a.rows(), b.rows());
  return r;
}

std::vector<int> OpenEndAlignment(const Eigen::Ref<const Eigen::MatrixXd>& partial, const Eigen::Ref<const Eigen::MatrixXd>& reference, bool z,
                                  double* distance) {
  const Eigen::MatrixXd D = z ? Accumulated(ZNormalise(partial), ZNormalise(reference)) : Accumulated(partial, reference);
  const Eigen::Index n = partial.rows();
  Eigen::Index jstar = 1;
  for (Eigen::Index j = 2; j < D.cols(); ++j)
    if (D(n, j) < D(n, jstar)) jstar = j;
  if (distance) *distance = std::sqrt(D(n, jstar));
  std::vector<int> rho(static_cast<size_t>(n), 0);
  for (const auto& [i, j] : Backtrack(D, n, jstar)) rho[static_cast<size_t>(i)] = std::max(rho[static_cast<size_t>(i)], j);
  return rho;
}

}  // namespace phri
