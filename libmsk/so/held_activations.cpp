#include "msk/so/held_activations.hpp"

#include <cmath>

#include "msk/core/error.hpp"

namespace msk {

HeldActivations::HeldActivations(const Table& table, const std::vector<std::string>& actuators, const std::string& file)
    : file_(file), table_(table), size_(actuators.size()) {
  if (table_.num_frames() < 1) throw ParseError(file, "has no rows");
  for (int c = 0; c < table_.num_columns(); ++c) {
    int a = -1;
    for (size_t k = 0; k < actuators.size(); ++k)
      if (actuators[k] == table_.labels[static_cast<size_t>(c)]) a = static_cast<int>(k);
    if (a < 0) throw ParseError(file, "column " + std::to_string(c + 2) + " '" + table_.labels[static_cast<size_t>(c)] + "' is not a muscle or reserve of the model");
    columns_.push_back(a);
    for (int k = 0; k < table_.num_frames(); ++k) {
      const double v = table_.values(k, c);
      if (!(v >= 0 && v <= 1))
        throw ParseError(file, "row " + std::to_string(k + 1) + ", column '" + table_.labels[static_cast<size_t>(c)] + "': activation " + std::to_string(v) +
                                   " is outside [0, 1]");
    }
  }
}

HeldActivations HeldActivations::Constant(const std::vector<std::string>& actuators, const std::vector<std::string>& held, double value) {
  HeldActivations h;
  h.size_ = actuators.size();
  h.constant_ = true;
  h.value_ = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(actuators.size()), std::nan(""));
  for (const std::string& m : held)
    for (size_t i = 0; i < actuators.size(); ++i)
      if (actuators[i] == m) {
        h.value_[static_cast<Eigen::Index>(i)] = value;
        h.columns_.push_back(static_cast<int>(i));
      }
  return h;
}

Eigen::VectorXd HeldActivations::At(double t) const {
  if (constant_) return value_;
  Eigen::VectorXd out = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(size_), std::nan(""));
  if (empty()) return out;
  const Eigen::VectorXd& T = table_.time;
  const double eps = 1e-9;
  if (t < T[0] - eps || t > T[T.size() - 1] + eps)
    throw ParseError(file_, "does not cover t = " + std::to_string(t) + " s (it spans " + std::to_string(T[0]) + " to " + std::to_string(T[T.size() - 1]) + " s)");
  for (size_t c = 0; c < columns_.size(); ++c) out[columns_[c]] = table_.ValueAt(static_cast<int>(c), t);
  return out;
}

}  // namespace msk
