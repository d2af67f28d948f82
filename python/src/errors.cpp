// pemo's error classes as Python exceptions with the same messages, and the numpy checks that
// turn bad arrays into pemo.InputError instead of undefined behaviour.

#include <cmath>
#include <sstream>

#include "bindings.hpp"
#include "pemo/core/error.hpp"

namespace pemo::python {

void registerErrors(py::module_& m) {
  // Translators run newest first, so each subclass is tried before pemo.Error itself.
  const auto base = py::register_exception<Error>(m, "Error", PyExc_Exception);
  base.doc() = "Base of every error pemo raises on purpose; the message names the file and key.";
  py::register_exception<ModelError>(m, "ModelError", base.ptr()).doc() =
      "The robot description is unusable (URDF content, inertias, topology).";
  py::register_exception<InputError>(m, "InputError", base.ptr()).doc() =
      "A file, option, array or value given by the caller is invalid.";
  py::register_exception<PluginError>(m, "PluginError", base.ptr()).doc() =
      "A cost plugin could not be found, loaded, created or evaluated.";
  py::register_exception<SolverError>(m, "SolverError", base.ptr()).doc() =
      "A solver backend failed outside its normal status reporting.";
}

namespace {

std::string shapeText(const Array& a) {
  std::ostringstream out;
  out << "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) out << (d ? ", " : "") << a.shape(d);
  out << (a.ndim() == 1 ? ",)" : ")");
  return out.str();
}

void checkFinite(const Array& a, const std::string& name) {
  const double* v = a.data();
  for (py::ssize_t i = 0; i < a.size(); ++i)
    if (!std::isfinite(v[i])) {
      std::ostringstream out;
      out << name << ": entry " << i << " (flat index) is " << v[i] << ", not a finite number";
      throw InputError(out.str());
    }
}

}  // namespace

Eigen::Map<const Eigen::VectorXd> vectorArgument(const Array& a, Eigen::Index n,
                                                 const std::string& name) {
  if (a.ndim() != 1 || a.shape(0) != n)
    throw InputError(name + ": expected an array of shape (" + std::to_string(n) + ",), got " +
                     shapeText(a));
  checkFinite(a, name);
  return {a.data(), n};
}

void checkMatrixArgument(const Array& a, Eigen::Index n, const std::string& name) {
  if (a.ndim() != 2 || a.shape(1) != n)
    throw InputError(name + ": expected an array of shape (M, " + std::to_string(n) + "), got " +
                     shapeText(a));
  checkFinite(a, name);
}

Array newArray(std::initializer_list<py::ssize_t> shape) {
  return Array(std::vector<py::ssize_t>(shape));
}

}  // namespace pemo::python
