// The skeleton registry: each skeleton type is described once, by its own files — its scene
// name, its keys (kind, whether required, what they mean) and how it is built from them. The
// scene parser reads any registered type's keys by their kinds, with line:column errors; the
// scene format's skeleton reference is generated from the same descriptions; every other
// capability (field, support, parametrization, enclosure, outline, capsule form) is a virtual
// of Skeleton, so a consumer never switches on the type.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "blobtex/skeleton/type_keys.h"

namespace blobtex {

class Skeleton;

struct SkeletonType {
    std::string name;     // the scene key, e.g. "line"
    std::string summary;  // what the skeleton is, for the reference
    std::vector<TypeKey> keys;
    // Builds the skeleton from checked values; throws (TypeArgs::Fail) on values that are
    // each valid but not together (a zero-length line).
    std::function<std::unique_ptr<Skeleton>(const TypeArgs&)> build;
};

// Adds a type (a test's, or a plug-in's); a name already registered is a programming error.
void RegisterSkeletonType(const SkeletonType& type);
// Every registered type, built-in ones first in registration order.
std::span<const SkeletonType* const> SkeletonTypes();
// The types the library ships (the first ones of SkeletonTypes()).
std::span<const SkeletonType* const> BuiltInSkeletonTypes();
const SkeletonType* FindSkeletonType(std::string_view name);

// The scene format's reference of skeleton types (Markdown): docs/scene-format.md holds it for
// the built-in ones, and a test checks that it is current.
std::string SkeletonReference(std::span<const SkeletonType* const> types = SkeletonTypes());

}  // namespace blobtex
