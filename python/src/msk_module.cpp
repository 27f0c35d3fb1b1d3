// msk._msk: libmsk for Python (python/msk/__init__.py re-exports it). Errors keep the
// libraries' one-line messages: msk.ParseError (a ValueError) carries "file:line:column: what",
// std::invalid_argument arrives as ValueError, and numerical failure stays per-frame data.

#include "msk_bindings.hpp"
#include "msk/core/error.hpp"
#include "msk/core/version.hpp"

PYBIND11_MODULE(_msk, m) {
  m.doc() = "libmsk: OpenSim models, kinematics, muscle paths, IK, ID, static optimisation, EMG";
  pybind11::register_local_exception<msk::ParseError>(m, "ParseError", PyExc_ValueError);
  m.attr("__version__") = MSK_VERSION_STRING;
  bindings::BindTables(m);
  bindings::BindModel(m);
  bindings::BindTools(m);
  bindings::BindEmg(m);
  bindings::BindMotion(m);
  bindings::BindEdits(m);  // methods of Model: after BindModel
  bindings::BindTrial(m);
}
