#pragma once

/// @file bindings.hpp
/// What the binding files of the `pemo` extension share: the registration functions each of
/// them defines, and the numpy conversions with pemo's size and finiteness checks.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include <memory>
#include <string>

#include "pemo/multibody/model.hpp"

namespace pemo::python {

namespace py = pybind11;

/// A float64 array in C order; any array-like (lists, ints) is converted, strings are not.
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// Models are immutable and shared by every object made from them (trajectories, results).
using ModelPtr = std::shared_ptr<const multibody::Model>;

void registerErrors(py::module_& m);
void registerModel(py::module_& m);
void registerCost(py::module_& m);
void registerSolve(py::module_& m);
void registerCatalog(py::module_& m);

/// The values of a 1-D array of @p n finite numbers called @p name in messages.
/// @throws pemo::InputError on another shape or a NaN / infinity.
Eigen::Map<const Eigen::VectorXd> vectorArgument(const Array& a, Eigen::Index n,
                                                 const std::string& name);

/// A 2-D (rows x @p n) array of finite numbers; rows = a.shape(0).
/// @throws pemo::InputError on another shape or a NaN / infinity.
void checkMatrixArgument(const Array& a, Eigen::Index n, const std::string& name);

/// A new C-order array of the given shape, owned by Python.
Array newArray(std::initializer_list<py::ssize_t> shape);

}  // namespace pemo::python
