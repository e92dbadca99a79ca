// The parts of the `blobtex._blobtex` extension module, each bound in its own file and put
// together by module.cpp.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "compiled_scene.h"

namespace blobtex::python {

namespace py = pybind11;

// field, gradient, weights, project, uv, color, trajectory (query_bindings.cpp).
void BindQueries(py::class_<CompiledScene>& cls);
// render, mesh and write_image (output_bindings.cpp).
void BindOutputs(py::module_& m, py::class_<CompiledScene>& cls);
// A YAML text as Python data (yaml_document.cpp).
py::object YamlToPython(const std::string& text);

}  // namespace blobtex::python
