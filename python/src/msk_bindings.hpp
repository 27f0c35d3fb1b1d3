#pragma once
// The registration functions of each part of msk._msk (msk_module.cpp calls them in order).

#include <pybind11/pybind11.h>

#include "array_arguments.hpp"
#include "gil_callback.hpp"

namespace bindings {

namespace py = pybind11;

void BindTables(py::module_& m);
void BindModel(py::module_& m);
void BindTools(py::module_& m);
void BindEmg(py::module_& m);
void BindMotion(py::module_& m);
void BindEdits(py::module_& m);
void BindTrial(py::module_& m);

}  // namespace bindings
