#include "phri/align/resample.hpp"

#include <algorithm>

namespace phri {

Eigen::MatrixXd ResampleRows(const Eigen::Ref<const Eigen::MatrixXd>& x, int n) {
  Eigen::MatrixXd out(n, x.cols());
  for (int k = 0; k < n; ++k) {
    const double s = n > 1 ? static_cast<double>(k) * static_cast<double>(x.rows() - 1) / (n - 1) : 0.0;
    const Eigen::Index i = std::min<Eigen::Index>(static_cast<Eigen::Index>(s), std::max<Eigen::Index>(x.rows() - 2, 0));
    const double w = x.rows() > 1 ? s - static_cast<double>(i) : 0.0;
    out.row(k) = x.rows() > 1 ? Eigen::RowVectorXd((1 - w) * x.row(i) + w * x.row(i + 1)) : Eigen::RowVectorXd(x.row(0));
  }
  return out;
}

}  // namespace phri
