#include "blobtex/skeleton/type_keys.h"

#include <sstream>

namespace blobtex {

std::string KindText(KeyKind kind) {
    switch (kind) {
        case KeyKind::Point:
            return "point";
        case KeyKind::Direction:
            return "non-zero vector";
        case KeyKind::Number:
            return "number";
        case KeyKind::Positive:
            return "number > 0";
        case KeyKind::Points:
            return "list of ≥ 2 points";
        case KeyKind::Flag:
            return "true/false";
        case KeyKind::Scale:
            return "number > 0, or a list of 3";
        case KeyKind::Rotation:
            return "`{axis: non-zero vector, degrees: number}`";
        case KeyKind::Names:
            return "list of pairs `[a, b]`";
        case KeyKind::Word:
            return "word";
        case KeyKind::Child:
            return "a node";
        case KeyKind::Children:
            return "non-empty list of nodes";
    }
    return "?";
}

const TypeArgs::Value& TypeArgs::Get(std::string_view key) const {
    const auto it = values_.find(key);
    BLOBTEX_CHECK(it != values_.end());  // a key the type did not declare, or optional and unset
    return it->second;
}

void TypeArgs::Fail(std::string_view key, const std::string& what, size_t element) const {
    const Value& v = Get(key);
    throw Error(element < v.elementLocs.size() ? v.elementLocs[element] : v.loc, what);
}

std::string KeyReference(const std::string& name, const std::string& summary,
                         std::span<const TypeKey> keys) {
    std::ostringstream md;
    md << "#### `" << name << "`: " << summary << "\n\n";
    md << "| key | type | default | meaning |\n|---|---|---|---|\n";
    for (const TypeKey& k : keys)
        md << "| `" << k.name << "` | " << KindText(k.kind) << " | "
           << (k.required ? "required" : k.defaultValue) << " | " << k.meaning << " |\n";
    md << "\n";
    return md.str();
}

}  // namespace blobtex
