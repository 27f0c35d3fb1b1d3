#pragma once
// The registration functions of each part of phri._phri.

#include <pybind11/pybind11.h>

#include "array_arguments.hpp"
#include "gil_callback.hpp"

namespace bindings {

namespace py = pybind11;

void BindRobot(py::module_& m);
void BindMotionPrimitives(py::module_& m);
void BindAssess(py::module_& m);

}  // namespace bindings
