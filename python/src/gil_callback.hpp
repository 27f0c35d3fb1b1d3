#pragma once
// Python callbacks from C++ running with the GIL released, for both extension modules.

#include <pybind11/pybind11.h>

#include <functional>
#include <memory>

namespace bindings {

namespace py = pybind11;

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
