// A registry of scene types (skeleton types, node types): the built-in ones first, in the order
// the library lists them, then any added at run time (a test's, a plug-in's), with stable
// addresses and unique names.
#pragma once

#include <deque>
#include <span>
#include <string_view>
#include <vector>

#include "blobtex/core/error.h"

namespace blobtex {

template <class Type>
class TypeRegistry {
  public:
    explicit TypeRegistry(std::vector<const Type*> builtIn)
        : types_(std::move(builtIn)), builtIn_(types_.size()) {}

    // A name already registered is a programming error.
    void Add(const Type& type) {
        BLOBTEX_CHECK(!Find(type.name));
        types_.push_back(&added_.emplace_back(type));
    }
    std::span<const Type* const> All() const { return types_; }
    std::span<const Type* const> BuiltIn() const { return All().first(builtIn_); }
    const Type* Find(std::string_view name) const {
        for (const Type* t : types_)
            if (t->name == name) return t;
        return nullptr;
    }

  private:
    std::vector<const Type*> types_;
    size_t builtIn_;
    std::deque<Type> added_;
};

}  // namespace blobtex
