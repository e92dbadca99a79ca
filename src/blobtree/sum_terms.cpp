#include "blobtex/blobtree/sum_terms.h"

#include "blobtex/blobtree/warp.h"

namespace blobtex {

Vec3 SumTerm::ToTerm(const Vec3& p) const noexcept {
    return warp ? localFromSum.Apply(warp->Inverse(warpFromSum.Apply(p))) : localFromSum.Apply(p);
}

namespace {

struct Walk {
    OpenSpaceChanges open;
    const std::function<void(const SumTerm&)>& visit;
    uint32_t spaces = 0;
    bool openedSum = false;

    // `at` is the term the walk would make of n: its maps and space.
    void Visit(const Node& n, const SumTerm& at) {
        if (n.Role() == NodeRole::Sum) {
            openedSum = true;
            n.ForEachChild([&](const Node& c) { Visit(c, at); });
            return;
        }
        if (open == OpenSpaceChanges::Yes) {
            SumTerm inner = at;
            bool opened = false;
            if (const Affine* down = n.AffineToChild()) {
                inner.localFromSum = Compose(*down, at.localFromSum);
                opened = true;
            } else if (const Warp* warp = n.WarpToChild(); warp && !at.warp) {
                inner.warp = warp;
                inner.warpFromSum = at.localFromSum;
                inner.localFromSum = Affine{};
                opened = true;
            }
            if (opened) {
                inner.space = ++spaces;
                n.ForEachChild([&](const Node& c) { Visit(c, inner); });
                return;
            }
        }
        SumTerm term = at;
        term.node = &n;
        visit(term);
    }
};

}  // namespace

bool ForEachSumTerm(const Node& n, OpenSpaceChanges open,
                    const std::function<void(const SumTerm&)>& visit) {
    Walk walk{open, visit};
    walk.Visit(n, SumTerm{});
    return walk.openedSum;
}

size_t SumTermCount(const Node& n) {
    size_t count = 0;
    ForEachSumTerm(n, OpenSpaceChanges::Yes, [&](const SumTerm&) { ++count; });
    return count;
}

}  // namespace blobtex
