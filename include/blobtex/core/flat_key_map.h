// A hash map from non-zero 64-bit keys to small values, stored flat: open addressing with
// linear probing in a power-of-two table, at most half full. The end-point cache looks up a
// lattice node for every node of every block it fills; std::unordered_map's prime bucket
// count costs a 64-bit division per look-up and its nodes a pointer chase each, which
// sampling the default render's CPU time found at 3% of an untextured render's (the
// instruction counts hide it: a division and a missed load are one instruction each).
// Keys must already be well mixed (the caller's hash, e.g. MixKey below); 0 marks an empty slot.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace blobtex {

// splitmix64's finaliser, a bijection that keeps 0 at 0: nearby keys (lattice indices,
// pointers) to unrelated slots, low bits and high bits alike.
inline uint64_t MixKey(uint64_t x) {
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ULL;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

template <class Value>
class FlatKeyMap {
  public:
    // The value stored under key, or null.
    const Value* Find(uint64_t key) const {
        if (slots_.empty()) return nullptr;
        for (size_t i = key & Mask();; i = (i + 1) & Mask()) {
            if (slots_[i].key == key) return &slots_[i].value;
            if (slots_[i].key == 0) return nullptr;
        }
    }
    // Stores value under key unless the key is present; the stored value either way.
    const Value& Insert(uint64_t key, Value value) {
        if (2 * (size_ + 1) > slots_.size()) Grow();
        size_t i = key & Mask();
        for (; slots_[i].key != 0; i = (i + 1) & Mask())
            if (slots_[i].key == key) return slots_[i].value;
        slots_[i] = {key, std::move(value)};
        ++size_;
        return slots_[i].value;
    }
    size_t Size() const { return size_; }

  private:
    struct Slot {
        uint64_t key = 0;
        Value value{};
    };
    size_t Mask() const { return slots_.size() - 1; }
    void Grow() {
        std::vector<Slot> old = std::move(slots_);
        slots_.assign(old.empty() ? 16 : 2 * old.size(), Slot{});
        size_ = 0;
        for (Slot& s : old)
            if (s.key != 0) Insert(s.key, std::move(s.value));
    }

    std::vector<Slot> slots_;
    size_t size_ = 0;
};

}  // namespace blobtex
