// The keys of a scene type (a skeleton or a model node), described once by the type itself:
// each key's name, kind, whether it is required and what it means. The scene parser reads a
// type's keys by their kinds, with line:column errors; the scene format's reference tables are
// generated from the same descriptions. Skeletons are the first layer that declares scene
// types, so the shared vocabulary lives here.
#pragma once

#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "blobtex/core/error.h"
#include "blobtex/math/vec.h"

namespace blobtex {

enum class KeyKind {
    Point,      // a list of 3 numbers
    Direction,  // a list of 3 numbers, not all zero
    Number,     // a finite number
    Positive,   // a number > 0
    Points,     // a list of at least two points
    Flag,       // true or false
    Scale,      // a number > 0, or a list of 3 of them
    Rotation,   // {axis: non-zero vector, degrees: number}
    Names,      // a list of pairs [a, b] of names or indices (edges of a graph)
    Word,       // one word of the type's choosing (checked by the type)
    Child,      // one model node (model nodes only)
    Children,   // a non-empty list of model nodes (model nodes only)
};

struct TypeKey {
    std::string name;
    KeyKind kind = KeyKind::Point;
    bool required = true;
    std::string meaning;       // one phrase for the reference
    std::string defaultValue;  // shown in the reference when not required
};

// The values of one scene node's keys, checked against their kinds by the parser, each with
// its location so that a type's own checks point at the key (or list element) they reject.
class TypeArgs {
  public:
    struct Value {
        std::vector<Vec3> vectors;       // Point, Direction, Scale, Rotation (axis): one;
                                         // Points: the list
        double number = 0;               // Number, Positive; Rotation: degrees
        bool flag = false;               // Flag
        std::vector<std::string> names;  // Names: the pairs, flattened; Word: the word
        FileLoc loc;
        std::vector<FileLoc> elementLocs;  // Points, Names: each element's
    };

    void Set(const std::string& key, Value value) { values_[key] = std::move(value); }
    // A key whose value is held elsewhere (a node's children): only where it was given.
    void SetLocation(const std::string& key, FileLoc loc) { values_[key].loc = std::move(loc); }
    bool Has(std::string_view key) const { return values_.find(key) != values_.end(); }
    const Vec3& Vector(std::string_view key) const { return Get(key).vectors.at(0); }
    const Vec3& VectorOr(std::string_view key, const Vec3& fallback) const {
        return Has(key) ? Vector(key) : fallback;
    }
    double Number(std::string_view key) const { return Get(key).number; }
    double NumberOr(std::string_view key, double fallback) const {
        return Has(key) ? Number(key) : fallback;
    }
    bool FlagOr(std::string_view key, bool fallback) const {
        return Has(key) ? Get(key).flag : fallback;
    }
    const std::vector<Vec3>& Points(std::string_view key) const { return Get(key).vectors; }
    const std::vector<std::string>& Names(std::string_view key) const { return Get(key).names; }
    const std::string& Word(std::string_view key) const { return Get(key).names.at(0); }
    // Bad input at the key (or at element `element` of a Points or Names key).
    [[noreturn]] void Fail(std::string_view key, const std::string& what,
                           size_t element = SIZE_MAX) const;

  private:
    const Value& Get(std::string_view key) const;
    std::map<std::string, Value, std::less<>> values_;
};

// How the reference names a kind ("number > 0").
std::string KindText(KeyKind kind);
// One type's section of the reference: a heading and a Markdown table of its keys.
std::string KeyReference(const std::string& name, const std::string& summary,
                         std::span<const TypeKey> keys);

}  // namespace blobtex
