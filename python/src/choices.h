// The named values the module's keyword arguments take, the library's names of them, as the
// command line's options take them (`mapping="zonenschein-global"`, `aov="uv"`); a wrong name
// is a ValueError listing the names.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "blobtex/attrib/texture_mapper.h"
#include "blobtex/render/renderer.h"

namespace blobtex::python {

template <class E>
E Choose(const std::string& argument, const std::string& value, const NamedChoices<E>& choices) {
    std::string names;
    for (const auto& [name, e] : choices) {
        if (value == name) return e;
        names += (names.empty() ? "" : ", ") + name;
    }
    throw pybind11::value_error(argument + "='" + value + "' is not one of " + names);
}

}  // namespace blobtex::python
