#pragma once
// Array arguments of a fixed shape for both extension modules.

#include <Eigen/Core>
#include <stdexcept>
#include <string>

namespace bindings {

/// An array argument of a fixed shape, taken as a dynamic one and checked here so that a wrong
/// shape is a ValueError naming the expected one (pybind11's own casters raise TypeError).
inline Eigen::MatrixXd Shaped(const Eigen::MatrixXd& a, Eigen::Index rows, Eigen::Index cols, const char* name) {
  if ((rows >= 0 && a.rows() != rows) || (cols >= 0 && a.cols() != cols))
    throw std::invalid_argument(std::string(name) + " must be " + (rows >= 0 ? std::to_string(rows) : std::string("N")) + " x " +
                                (cols >= 0 ? std::to_string(cols) : std::string("N")) + ", not " + std::to_string(a.rows()) + " x " + std::to_string(a.cols()));
  return a;
}
inline Eigen::VectorXd Sized(const Eigen::VectorXd& v, Eigen::Index size, const char* name) {
  if (v.size() != size) throw std::invalid_argument(std::string(name) + " must have " + std::to_string(size) + " entries, not " + std::to_string(v.size()));
  return v;
}

}  // namespace bindings
