// The registered skeleton types. A new built-in type adds one line to BuiltInTypes().
#include "blobtex/skeleton/circle.h"
#include "blobtex/skeleton/cone.h"
#include "blobtex/skeleton/line.h"
#include "blobtex/skeleton/point.h"
#include "blobtex/skeleton/polyline.h"
#include "blobtex/skeleton/type_registry.h"

namespace blobtex {

namespace {

std::vector<const SkeletonType*> BuiltInTypes() {
    return {&PointSkeleton::Description(), &LineSkeleton::Description(),
            &ConeSkeleton::Description(), &CircleSkeleton::Description(),
            &PolylineSkeleton::Description()};
}

TypeRegistry<SkeletonType>& TheRegistry() {
    static TypeRegistry<SkeletonType> registry(BuiltInTypes());
    return registry;
}

}  // namespace

void RegisterSkeletonType(const SkeletonType& type) { TheRegistry().Add(type); }

std::span<const SkeletonType* const> SkeletonTypes() { return TheRegistry().All(); }

std::span<const SkeletonType* const> BuiltInSkeletonTypes() { return TheRegistry().BuiltIn(); }

const SkeletonType* FindSkeletonType(std::string_view name) { return TheRegistry().Find(name); }

std::string SkeletonReference(std::span<const SkeletonType* const> types) {
    std::string md;
    for (const SkeletonType* t : types) md += KeyReference(t->name, t->summary, t->keys);
    return md;
}

}  // namespace blobtex
