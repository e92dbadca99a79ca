// The registered skeleton types. A new built-in type adds one line to BuiltInTypes().
#include <deque>
#include <sstream>

#include "blobtex/skeleton/circle.h"
#include "blobtex/skeleton/cone.h"
#include "blobtex/skeleton/line.h"
#include "blobtex/skeleton/point.h"
#include "blobtex/skeleton/polyline.h"

namespace blobtex {

namespace {

std::vector<const SkeletonType*> BuiltInTypes() {
    return {&PointSkeleton::Description(), &LineSkeleton::Description(),
            &ConeSkeleton::Description(), &CircleSkeleton::Description(),
            &PolylineSkeleton::Description()};
}

struct Registry {
    std::vector<const SkeletonType*> types = BuiltInTypes();
    size_t builtIn = types.size();
    std::deque<SkeletonType> added;  // stable addresses for types registered at run time
};

Registry& TheRegistry() {
    static Registry registry;
    return registry;
}

std::string KindText(KeyKind kind) {
    switch (kind) {
        case KeyKind::Point:
            return "point";
        case KeyKind::Direction:
            return "non-zero vector";
        case KeyKind::Positive:
            return "number > 0";
        case KeyKind::Points:
            return "list of ≥ 2 points";
        case KeyKind::Flag:
            return "true/false";
    }
    return "?";
}

}  // namespace

void RegisterSkeletonType(const SkeletonType& type) {
    Registry& r = TheRegistry();
    BLOBTEX_CHECK(!FindSkeletonType(type.name));
    r.types.push_back(&r.added.emplace_back(type));
}

std::span<const SkeletonType* const> SkeletonTypes() { return TheRegistry().types; }

std::span<const SkeletonType* const> BuiltInSkeletonTypes() {
    return SkeletonTypes().first(TheRegistry().builtIn);
}

const SkeletonType* FindSkeletonType(std::string_view name) {
    for (const SkeletonType* t : SkeletonTypes())
        if (t->name == name) return t;
    return nullptr;
}

const SkeletonArgs::Value& SkeletonArgs::Get(std::string_view key) const {
    const auto it = values_.find(key);
    BLOBTEX_CHECK(it != values_.end());  // a key the type did not declare, or optional and unset
    return it->second;
}

void SkeletonArgs::Fail(std::string_view key, const std::string& what, size_t element) const {
    const Value& v = Get(key);
    throw Error(element < v.elementLocs.size() ? v.elementLocs[element] : v.loc, what);
}

std::string SkeletonReference(std::span<const SkeletonType* const> types) {
    std::ostringstream md;
    for (const SkeletonType* t : types) {
        md << "#### `" << t->name << "`: " << t->summary << "\n\n";
        md << "| key | type | default | meaning |\n|---|---|---|---|\n";
        for (const SkeletonKey& k : t->keys)
            md << "| `" << k.name << "` | " << KindText(k.kind) << " | "
               << (k.required ? "required" : k.defaultValue) << " | " << k.meaning << " |\n";
        md << "\n";
    }
    return md.str();
}

}  // namespace blobtex
