#include "blobtex/blobtree/sum_terms.h"

namespace blobtex {

namespace {

struct Walk {
    OpenTransforms open;
    const std::function<void(const SumTerm&)>& visit;
    uint32_t spaces = 0;
    bool openedSum = false;

    void Visit(const Node& n, const Affine& localFromSum, uint32_t space) {
        if (n.Role() == NodeRole::Sum) {
            openedSum = true;
            n.ForEachChild([&](const Node& c) { Visit(c, localFromSum, space); });
            return;
        }
        if (open == OpenTransforms::Yes) {
            if (const Affine* down = n.AffineToChild()) {
                const Affine composed = Compose(*down, localFromSum);
                const uint32_t inner = ++spaces;
                n.ForEachChild([&](const Node& c) { Visit(c, composed, inner); });
                return;
            }
        }
        visit({&n, localFromSum, space});
    }
};

}  // namespace

bool ForEachSumTerm(const Node& n, OpenTransforms open,
                    const std::function<void(const SumTerm&)>& visit) {
    Walk walk{open, visit};
    walk.Visit(n, Affine{}, 0);
    return walk.openedSum;
}

size_t SumTermCount(const Node& n) {
    size_t count = 0;
    ForEachSumTerm(n, OpenTransforms::Yes, [&](const SumTerm&) { ++count; });
    return count;
}

}  // namespace blobtex
