// `blobtex._blobtex`: the C++ core under the `blobtex` package (python/blobtex/). Scenes are
// parsed by the scene parser from their text; the package's Python side builds that text from
// dicts in the scene files' vocabulary, and generates its builders (`blobtex.point`, ...) from
// the type registries exported here. Bad input raises `blobtex.Error`, a ValueError whose
// message is the command line's, `FILE:LINE:COL: what was expected`.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "blobtex/attrib/texture_mapper.h"
#include "blobtex/blobtree/node_type.h"
#include "blobtex/io/examples.h"
#include "blobtex/query/point_queries.h"
#include "blobtex/skeleton/type_registry.h"

namespace blobtex::python {

namespace {

const char* KindName(KeyKind kind) {
    switch (kind) {
        case KeyKind::Point:
            return "point";
        case KeyKind::Direction:
            return "direction";
        case KeyKind::Number:
            return "number";
        case KeyKind::Positive:
            return "positive";
        case KeyKind::Points:
            return "points";
        case KeyKind::Flag:
            return "flag";
        case KeyKind::Scale:
            return "scale";
        case KeyKind::Rotation:
            return "rotation";
        case KeyKind::Names:
            return "names";
        case KeyKind::Word:
            return "word";
        case KeyKind::Child:
            return "child";
        case KeyKind::Children:
            return "children";
    }
    return "?";
}

py::list Keys(const std::vector<TypeKey>& keys) {
    py::list out;
    for (const TypeKey& k : keys)
        out.append(py::dict(py::arg("name") = k.name, py::arg("kind") = KindName(k.kind),
                            py::arg("required") = k.required, py::arg("meaning") = k.meaning,
                            py::arg("default") = k.defaultValue));
    return out;
}

// The registered skeleton and node types, as the Python builders are generated from them.
py::list RegisteredTypes() {
    py::list out;
    for (const SkeletonType* t : SkeletonTypes())
        out.append(py::dict(py::arg("name") = t->name, py::arg("summary") = t->summary,
                            py::arg("primitive") = true, py::arg("list_form") = false,
                            py::arg("keys") = Keys(t->keys)));
    for (const NodeType* t : NodeTypes())
        out.append(py::dict(py::arg("name") = t->name, py::arg("summary") = t->summary,
                            py::arg("primitive") = false, py::arg("list_form") = t->listForm,
                            py::arg("keys") = Keys(t->keys)));
    return out;
}

py::list ExampleList() {
    py::list out;
    for (const Example& e : Examples()) out.append(py::make_tuple(e.name, e.description, e.yaml));
    return out;
}

}  // namespace

}  // namespace blobtex::python

PYBIND11_MODULE(_blobtex, m) {
    namespace py = pybind11;
    using namespace blobtex;
    using namespace blobtex::python;
    m.doc() = "The C++ core of blobtex; use the `blobtex` package, not this module.";
    static py::exception<Error> error(m, "Error", PyExc_ValueError);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const Error& e) {
            error(e.what());
        }
    });

    py::class_<CompiledScene> cls(m, "_CompiledScene");
    cls.def(py::init<const std::string&, const std::string&, const std::string&>(), py::arg("text"),
            py::arg("source"), py::arg("base_dir"), py::call_guard<py::gil_scoped_release>())
        .def_property_readonly("primitive_names",
                               [](const CompiledScene& s) {
                                   std::vector<std::string> names;
                                   for (const Primitive* p : s.scene.primitives)
                                       names.push_back(p->Name());
                                   return names;
                               })
        .def_property_readonly("iso", [](const CompiledScene& s) { return s.scene.iso; })
        .def_property_readonly("source", [](const CompiledScene& s) { return s.scene.source; })
        .def_property_readonly(
            "mapping",
            [](const CompiledScene& s) {
                return MappingModeName(s.scene.mapping.value_or(MappingMode::Field));
            })
        .def_property_readonly("bounds", [](const CompiledScene& s) {
            const Box& b = s.queries->Field().Bounds();
            return py::make_tuple(py::make_tuple(b.lo.x, b.lo.y, b.lo.z),
                                  py::make_tuple(b.hi.x, b.hi.y, b.hi.z));
        });
    BindQueries(cls);
    BindOutputs(m, cls);

    m.def("read_scene_text", &ReadSceneText, py::arg("path"));
    m.def("scene_base_dir", &SceneBaseDir, py::arg("path"));
    m.def("yaml_to_python", &YamlToPython, py::arg("text"));
    m.def("type_registry", &RegisteredTypes);
    m.def("examples", &ExampleList);
    m.attr("default_example") = DefaultExampleName;
    py::list methods;
    for (MappingMethod mm : {MappingMethod::ClosedForm, MappingMethod::Trajectory,
                             MappingMethod::Auxiliary, MappingMethod::Fallback})
        methods.append(MappingMethodName(mm));
    m.attr("mapping_methods") = methods;  // uv()'s method codes index this list; -1: outside
}
