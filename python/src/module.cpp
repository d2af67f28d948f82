// The extension module pemo._pemo; the package pemo (pemo/__init__.py) re-exports it.

#include "bindings.hpp"

PYBIND11_MODULE(_pemo, m) {
  m.doc() = "pemo: optimal point-to-point motions of robot arms (C++ core bindings)";
  m.attr("__version__") = PEMO_VERSION_TEXT;
  pemo::python::registerErrors(m);
  pemo::python::registerModel(m);
  pemo::python::registerCost(m);
  pemo::python::registerSolve(m);
  pemo::python::registerCatalog(m);
}
