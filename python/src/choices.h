// The named values the module's keyword arguments take, spelled as the command line's
// options spell them (`mapping="zonenschein-global"`, `aov="uv"`); a wrong name is a
// ValueError listing the names.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <utility>
#include <vector>

#include "blobtex/attrib/texture_mapper.h"
#include "blobtex/render/renderer.h"

namespace blobtex::python {

template <class E>
using Choices = std::vector<std::pair<const char*, E>>;

template <class E>
E Choose(const std::string& argument, const std::string& value, const Choices<E>& choices) {
    std::string names;
    for (const auto& [name, e] : choices) {
        if (value == name) return e;
        names += (names.empty() ? "" : ", ") + std::string(name);
    }
    throw pybind11::value_error(argument + "='" + value + "' is not one of " + names);
}

inline const Choices<MappingMode>& MappingChoices() {
    static const Choices<MappingMode> c = [] {
        Choices<MappingMode> all;
        for (MappingMode m : {MappingMode::Field, MappingMode::Direct, MappingMode::None,
                              MappingMode::ZonenscheinGlobal, MappingMode::ZonenscheinPerPrimitive})
            all.emplace_back(MappingModeName(m), m);
        return all;
    }();
    return c;
}

inline const Choices<Aov>& AovChoices() {
    static const Choices<Aov> c = {{"none", Aov::None},
                                   {"normal", Aov::Normal},
                                   {"depth", Aov::Depth},
                                   {"weights", Aov::Weights},
                                   {"primitive", Aov::Primitive},
                                   {"steps", Aov::Steps},
                                   {"uv", Aov::Uv},
                                   {"trajectory-steps", Aov::TrajectorySteps}};
    return c;
}

inline const Choices<Intersector>& IntersectorChoices() {
    static const Choices<Intersector> c = {{"polynomial", Intersector::Polynomial},
                                           {"segment", Intersector::Segment},
                                           {"sphere", Intersector::Sphere}};
    return c;
}

inline const Choices<Filter>& FilterChoices() {
    static const Choices<Filter> c = {{"box", Filter::Box}, {"gaussian", Filter::Gaussian}};
    return c;
}

}  // namespace blobtex::python
