// The array queries of `blobtex.Scene` (field, gradient, weights, project, uv, color,
// trajectory): arguments checked with the GIL held, the work done without it, over oneTBB.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "choices.h"
#include "compiled_scene.h"
#include "point_arguments.h"

namespace blobtex::python {

namespace {

using Points = py::array_t<double, py::array::c_style>;

size_t PrimitiveIndex(const CompiledScene& s, const py::handle& primitive) {
    const size_t n = s.scene.primitives.size();
    if (py::isinstance<py::str>(primitive)) {
        const std::string name = primitive.cast<std::string>();
        if (const auto i = s.queries->FindPrimitive(name)) return *i;
        std::string names;
        for (const Primitive* p : s.scene.primitives)
            names += (names.empty() ? "" : ", ") + p->Name();
        throw py::key_error("no primitive named '" + name + "'; the scene's primitives are " +
                            names);
    }
    if (PyIndex_Check(primitive.ptr())) {  // an int, or NumPy's integers
        const auto i = py::int_(py::reinterpret_borrow<py::object>(primitive)).cast<long long>();
        if (i < 0 || static_cast<size_t>(i) >= n)
            throw py::index_error("primitive index " + std::to_string(i) + " is not in [0, " +
                                  std::to_string(n) + ")");
        return static_cast<size_t>(i);
    }
    throw py::type_error("primitive: expected a name (str) or an index (int)");
}

// Runs query(points) with the GIL released, then raises for a point that was not finite.
template <class Query>
void RunChecked(const Query& query) {
    PointQueries::Checked bad;
    {
        py::gil_scoped_release free;
        bad = query();
    }
    CheckFinite("points", bad);
}

// A query writing `width` doubles per point (none: one, and a 1-D result).
template <class Query>
py::array_t<double> PerPoint(const py::handle& points, py::ssize_t width, const Query& query) {
    Points held;
    const PointArray p = PointsArgument(points, "points", held);
    const auto n = static_cast<py::ssize_t>(p.count);
    py::array_t<double> out = width ? NewArray({n, width}) : NewArray({n});
    double* o = out.mutable_data();
    RunChecked([&] { return query(p, o); });
    return out;
}

py::array_t<double> Field(const CompiledScene& s, const py::handle& points, int threads) {
    return PerPoint(points, 0,
                    [&](PointArray p, double* o) { return s.queries->Values(p, o, threads); });
}

py::array_t<double> Gradient(const CompiledScene& s, const py::handle& points, int threads) {
    return PerPoint(points, 3,
                    [&](PointArray p, double* o) { return s.queries->Gradients(p, o, threads); });
}

py::array_t<double> Weights(const CompiledScene& s, const py::handle& points, int threads) {
    const auto n = static_cast<py::ssize_t>(s.scene.primitives.size());
    return PerPoint(points, n,
                    [&](PointArray p, double* o) { return s.queries->Weights(p, o, threads); });
}

py::array_t<double> Color(const CompiledScene& s, const py::handle& points,
                          const std::string& mapping, int threads) {
    const MappingMode mode = Choose("mapping", mapping, MappingModeNames());
    return PerPoint(
        points, 3, [&](PointArray p, double* o) { return s.queries->Colors(p, mode, o, threads); });
}

py::tuple Project(const CompiledScene& s, const py::handle& points, int threads) {
    Points held;
    const PointArray p = PointsArgument(points, "points", held);
    const auto n = static_cast<py::ssize_t>(p.count);
    py::array_t<double> out = NewArray({n, 3});
    py::array_t<bool> ok(n);
    double* o = out.mutable_data();
    static_assert(sizeof(bool) == sizeof(uint8_t));
    auto* k = reinterpret_cast<uint8_t*>(ok.mutable_data());
    RunChecked([&] { return s.queries->Project(p, o, k, threads); });
    return py::make_tuple(out, ok);
}

py::tuple Uv(const CompiledScene& s, const py::handle& points, const py::handle& primitive,
             const std::string& mapping, int threads) {
    Points held;
    const PointArray p = PointsArgument(points, "points", held);
    const size_t c = PrimitiveIndex(s, primitive);
    const MappingMode mode = Choose("mapping", mapping, MappingModeNames());
    const auto count = static_cast<py::ssize_t>(p.count);
    py::array_t<double> uv = NewArray({count, 2}), end = NewArray({count, 3});
    py::array_t<int8_t> method(count);
    py::array_t<int32_t> steps(count);
    const UvArrays out{uv.mutable_data(), method.mutable_data(), steps.mutable_data(),
                       end.mutable_data()};
    RunChecked([&] { return s.queries->Uvs(p, c, mode, out, threads); });
    return py::make_tuple(uv, method, steps, end);
}

py::array_t<double> Trajectory(const CompiledScene& s, const py::handle& point,
                               const py::handle& primitive) {
    Points held;
    const PointArray p = PointsArgument(point, "point", held);
    if (p.count != 1) throw py::value_error("point: expected one point, shape (3,) or (1, 3)");
    CheckFinite("point", FirstNonFinite(p, 0, 1));
    const size_t c = PrimitiveIndex(s, primitive);
    std::vector<Vec3> path;
    {
        py::gil_scoped_release free;
        path = s.queries->Trajectory(p[0], c);
    }
    py::array_t<double> out = NewArray({static_cast<py::ssize_t>(path.size()), 3});
    double* o = out.mutable_data();
    for (size_t i = 0; i < path.size(); ++i)
        o[3 * i] = path[i].x, o[3 * i + 1] = path[i].y, o[3 * i + 2] = path[i].z;
    return out;
}

}  // namespace

void BindQueries(py::class_<CompiledScene>& cls) {
    cls.def("field", &Field, py::arg("points"), py::arg("threads") = 0)
        .def("gradient", &Gradient, py::arg("points"), py::arg("threads") = 0)
        .def("weights", &Weights, py::arg("points"), py::arg("threads") = 0)
        .def("project", &Project, py::arg("points"), py::arg("threads") = 0)
        .def("uv", &Uv, py::arg("points"), py::arg("primitive"), py::arg("mapping"),
             py::arg("threads") = 0)
        .def("color", &Color, py::arg("points"), py::arg("mapping"), py::arg("threads") = 0)
        .def("trajectory", &Trajectory, py::arg("point"), py::arg("primitive"))
        .def("primitive_index", &PrimitiveIndex, py::arg("primitive"));
}

}  // namespace blobtex::python
