// The arrays the module's queries take: (N, 3) points of any real dtype (converted to float64,
// C order), every coordinate finite. Anything else is a ValueError naming the expected shape
// (shape and dtype before any work starts; a coordinate that is not finite as it is read).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <optional>
#include <string>

#include "blobtex/query/point_queries.h"

namespace blobtex::python {

namespace py = pybind11;

// The points of `obj`, whose storage `held` keeps alive; `what` names the argument in errors.
// Whether they are finite is checked by the queries as they read them (CheckFinite).
PointArray PointsArgument(const py::handle& obj, const std::string& what,
                          py::array_t<double, py::array::c_style>& held);

// Raises the ValueError for a query's first point that is not finite, if there was one.
void CheckFinite(const std::string& what, const std::optional<size_t>& firstBad);

// A new C-order float64 array of the given shape (owned by NumPy).
py::array_t<double> NewArray(std::initializer_list<py::ssize_t> shape);

}  // namespace blobtex::python
