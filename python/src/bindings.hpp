#pragma once
// What the extension modules share: the registration functions of each part of msk._msk, and
// how a Python callable is called back from C++ that runs with the GIL released.

#include <pybind11/pybind11.h>

#include <functional>
#include <memory>

namespace bindings {

namespace py = pybind11;

void BindTables(py::module_& m);
void BindModel(py::module_& m);
void BindTools(py::module_& m);
void BindEmg(py::module_& m);
void BindMotion(py::module_& m);

/// A Python callable as a std::function that long C++ calls may invoke with the GIL released:
/// each call takes the GIL, and the callable is held by a shared_ptr whose copies (std::function
/// copies it freely) never touch Python's reference counts; the last one takes the GIL to let go.
/// None gives an empty function.
template <typename... A>
std::function<void(A...)> CallWithGil(const py::object& f) {
  if (f.is_none()) return {};
  std::shared_ptr<py::object> held(new py::object(f), [](py::object* o) {
    py::gil_scoped_acquire gil;
    delete o;
  });
  return [held](A... a) {
    py::gil_scoped_acquire gil;
    (*held)(a...);
  };
}

}  // namespace bindings
