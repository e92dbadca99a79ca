// The skeleton registry: each skeleton type is described once, by its own files — its scene
// name, its keys (kind, whether required, what they mean) and how it is built from them. The
// scene parser reads any registered type's keys by their kinds, with line:column errors; the
// scene format's skeleton reference is generated from the same descriptions; every other
// capability (field, support, parametrization, enclosure, outline, capsule form) is a virtual
// of Skeleton, so a consumer never switches on the type.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "blobtex/core/error.h"
#include "blobtex/math/vec.h"

namespace blobtex {

class Skeleton;

enum class KeyKind {
    Point,      // a list of 3 numbers
    Direction,  // a list of 3 numbers, not all zero
    Positive,   // a number > 0
    Points,     // a list of at least two points
    Flag,       // true or false
};

struct SkeletonKey {
    std::string name;
    KeyKind kind = KeyKind::Point;
    bool required = true;
    std::string meaning;       // one phrase for the reference
    std::string defaultValue;  // shown in the reference when not required
};

// The values of one scene node's skeleton keys, checked against their kinds by the parser,
// each with its location so that a type's own checks point at the key (or list element) they
// reject.
class SkeletonArgs {
  public:
    struct Value {
        std::vector<Vec3> vectors;  // Point, Direction: one; Points: the list
        double number = 0;          // Positive
        bool flag = false;          // Flag
        FileLoc loc;
        std::vector<FileLoc> elementLocs;  // Points: each element's
    };

    void Set(const std::string& key, Value value) { values_[key] = std::move(value); }
    bool Has(std::string_view key) const { return values_.find(key) != values_.end(); }
    const Vec3& Vector(std::string_view key) const { return Get(key).vectors.at(0); }
    const Vec3& VectorOr(std::string_view key, const Vec3& fallback) const {
        return Has(key) ? Vector(key) : fallback;
    }
    double Number(std::string_view key) const { return Get(key).number; }
    bool FlagOr(std::string_view key, bool fallback) const {
        return Has(key) ? Get(key).flag : fallback;
    }
    const std::vector<Vec3>& Points(std::string_view key) const { return Get(key).vectors; }
    // Bad input at the key (or at element `element` of a Points key).
    [[noreturn]] void Fail(std::string_view key, const std::string& what,
                           size_t element = SIZE_MAX) const;

  private:
    const Value& Get(std::string_view key) const;
    std::map<std::string, Value, std::less<>> values_;
};

struct SkeletonType {
    std::string name;     // the scene key, e.g. "line"
    std::string summary;  // what the skeleton is, for the reference
    std::vector<SkeletonKey> keys;
    // Builds the skeleton from checked values; throws (SkeletonArgs::Fail) on values that are
    // each valid but not together (a zero-length line).
    std::function<std::unique_ptr<Skeleton>(const SkeletonArgs&)> build;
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
