// A scene's YAML as Python data (dicts in file order, lists, numbers, strings, booleans and
// None), read with the same YAML reader as the scene parser, so that `Scene.load(path).to_dict()`
// holds what the file says. Plain scalars are typed by YAML 1.2's core schema; quoted ones are
// strings.
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>

#include "bindings.h"

namespace blobtex::python {

namespace {

bool IsOneOf(const std::string& s, std::initializer_list<const char*> words) {
    for (const char* w : words)
        if (s == w) return true;
    return false;
}

// YAML 1.2 core schema: [-+]?[0-9]+.
bool IsInteger(const std::string& s) {
    const size_t start = !s.empty() && (s[0] == '-' || s[0] == '+');
    if (start == s.size()) return false;
    for (size_t i = start; i < s.size(); ++i)
        if (s[i] < '0' || s[i] > '9') return false;
    return true;
}

// [-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?, or an infinity or NaN.
bool IsReal(const std::string& s) {
    size_t i = !s.empty() && (s[0] == '-' || s[0] == '+');
    const std::string rest = s.substr(i);
    if (IsOneOf(rest, {".inf", ".Inf", ".INF"})) return true;
    if (i == 0 && IsOneOf(s, {".nan", ".NaN", ".NAN"})) return true;
    const auto digits = [&] {
        const size_t from = i;
        while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
        return i - from;
    };
    size_t mantissa = digits();
    if (i < s.size() && s[i] == '.') {
        ++i;
        mantissa += digits();
    }
    if (mantissa == 0) return false;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
        if (digits() == 0) return false;
    }
    return i == s.size();
}

py::object Scalar(const YAML::Node& node) {
    const std::string& s = node.Scalar();
    if (node.Tag() == "!") return py::str(s);  // quoted: a string whatever it spells
    if (IsOneOf(s, {"", "~", "null", "Null", "NULL"})) return py::none();
    if (IsOneOf(s, {"true", "True", "TRUE"})) return py::bool_(true);
    if (IsOneOf(s, {"false", "False", "FALSE"})) return py::bool_(false);
    if (IsInteger(s)) return py::int_(py::str(s));  // any size
    if (IsReal(s)) return py::float_(node.as<double>());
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
