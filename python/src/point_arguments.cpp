#include "point_arguments.h"

#include <cmath>
#include <vector>

namespace blobtex::python {

PointArray PointsArgument(const py::handle& obj, const std::string& what,
                          py::array_t<double, py::array::c_style>& held) {
    const py::array any = py::array::ensure(obj);
    if (!any) throw py::value_error(what + ": expected an array of shape (N, 3)");
    const char kind = any.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u')
        throw py::value_error(what + ": expected real numbers of shape (N, 3), got dtype " +
                              std::string(py::str(any.dtype())));
    if (any.ndim() != 2 || any.shape(1) != 3) {
        std::string shape = "(";
        for (py::ssize_t d = 0; d < any.ndim(); ++d)
            shape += (d ? ", " : "") + std::to_string(any.shape(d));
        shape += any.ndim() == 1 ? ",)" : ")";
        throw py::value_error(what + ": expected shape (N, 3), got " + shape);
    }
    held = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(any);
    if (!held) throw py::value_error(what + ": cannot be read as float64");
    return {held.data(), static_cast<size_t>(held.shape(0))};
}

void CheckFinite(const std::string& what, const std::optional<size_t>& firstBad) {
    if (firstBad)
        throw py::value_error(what + ": point " + std::to_string(*firstBad) +
                              " is not finite (NaN or infinite coordinates)");
}

py::array_t<double> NewArray(std::initializer_list<py::ssize_t> shape) {
    return py::array_t<double>(std::vector<py::ssize_t>(shape));
}

}  // namespace blobtex::python
