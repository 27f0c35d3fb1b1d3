#pragma once
/// @file
/// A frame placed by six numbers as the tools take them on the command line and in trial
/// manifests: x y z (m) then roll pitch yaw (rad), rotation R = Rz(yaw)·Ry(pitch)·Rx(roll).

#include "phri/core/frames.hpp"

namespace trial {

phri::Transform PlacementFromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw);

}  // namespace trial
