#include "phri/mp/phase_reference.hpp"

#include <algorithm>
#include <stdexcept>

#include "phri/align/resample.hpp"

namespace phri {

Eigen::MatrixXd PhaseReference(const std::vector<PhripDemonstration>& demos) {
  if (demos.empty()) throw std::invalid_argument("phase reference: no demonstrations");
  std::vector<Eigen::Index> len;
  for (const auto& d : demos) len.push_back(d.positions.rows());
  std::nth_element(len.begin(), len.begin() + static_cast<long>(len.size() / 2), len.end());
  const int n = static_cast<int>(len[len.size() / 2]);
  Eigen::MatrixXd ref = Eigen::MatrixXd::Zero(n, demos[0].positions.cols());
  for (const auto& d : demos) ref += ResampleRows(d.positions, n);
  return ref / static_cast<double>(demos.size());
}

}  // namespace phri
