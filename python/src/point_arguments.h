// The arrays the module's queries take: (N, 3) points of any real dtype (converted to float64,
// C order), every coordinate finite. Anything else is a ValueError naming the expected shape,
// raised before any work starts.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

#include "blobtex/query/point_queries.h"

namespace blobtex::python {

namespace py = pybind11;

// The points of `obj`, whose storage `held` keeps alive; `what` names the argument in errors.
PointArray PointsArgument(const py::handle& obj, const std::string& what,
                          py::array_t<double, py::array::c_style>& held);

// A new C-order float64 array of the given shape (owned by NumPy).
py::array_t<double> NewArray(std::initializer_list<py::ssize_t> shape);

}  // namespace blobtex::python
