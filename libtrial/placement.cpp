#include "trial/placement.hpp"

#include <Eigen/Geometry>

namespace trial {

phri::Transform PlacementFromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw) {
  phri::Transform X = phri::Transform::Identity();
  X.translation() << x, y, z;
  X.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return X;
}

}  // namespace trial
