// phri._phri: libphri for Python (python/phri/__init__.py re-exports it). phri.ParseError (a
// ValueError) carries the libraries' "file:line: what".

#include "phri/core/error.hpp"
#include "phri_bindings.hpp"

PYBIND11_MODULE(_phri, m) {
  m.doc() = "libphri: the robot, movement primitives and intent inference (pHRIP), assessment";
  pybind11::register_local_exception<phri::ParseError>(m, "ParseError", PyExc_ValueError);
  bindings::BindRobot(m);
  bindings::BindMotionPrimitives(m);
  bindings::BindAssess(m);
}
