// A scene's YAML as Python data (dicts in file order, lists, numbers, strings, booleans and
// None), read with the same YAML reader as the scene parser, so that `Scene.load(path).to_dict()`
// holds what the file says. Plain scalars are typed by YAML 1.2's core schema; quoted ones are
// strings.
#include <yaml-cpp/yaml.h>

#include <regex>

#include "bindings.h"

namespace blobtex::python {

namespace {

py::object Scalar(const YAML::Node& node) {
    const std::string& s = node.Scalar();
    if (node.Tag() == "!") return py::str(s);  // quoted: a string whatever it spells
    static const std::regex null("~|null|Null|NULL|");
    static const std::regex yes("true|True|TRUE"), no("false|False|FALSE");
    static const std::regex integer("[-+]?[0-9]+");
    static const std::regex real(
        "[-+]?(\\.[0-9]+|[0-9]+(\\.[0-9]*)?)([eE][-+]?[0-9]+)?|[-+]?\\.(inf|Inf|INF)|\\.(nan|NaN|"
        "NAN)");
    if (std::regex_match(s, null)) return py::none();
    if (std::regex_match(s, yes)) return py::bool_(true);
    if (std::regex_match(s, no)) return py::bool_(false);
    if (std::regex_match(s, integer)) return py::int_(py::str(s));  // any size
    if (std::regex_match(s, real)) return py::float_(node.as<double>());
    return py::str(s);
}

py::object ToPython(const YAML::Node& node) {
    switch (node.Type()) {
        case YAML::NodeType::Map: {
            py::dict d;
            for (const auto& kv : node) d[ToPython(kv.first)] = ToPython(kv.second);
            return d;
        }
        case YAML::NodeType::Sequence: {
            py::list l;
            for (const auto& e : node) l.append(ToPython(e));
            return l;
        }
        case YAML::NodeType::Scalar:
            return Scalar(node);
        case YAML::NodeType::Null:
        case YAML::NodeType::Undefined:
            break;
    }
    return py::none();
}

}  // namespace

py::object YamlToPython(const std::string& text) {
    try {
        return ToPython(YAML::Load(text));
    } catch (const YAML::Exception& e) {
        throw py::value_error(std::string("not YAML: ") + e.what());
    }
}

}  // namespace blobtex::python
