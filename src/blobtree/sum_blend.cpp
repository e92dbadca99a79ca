#include "blobtex/blobtree/sum_blend.h"

#include <algorithm>

#include "blobtex/blobtree/eq3_shares.h"
#include "blobtex/blobtree/sum_terms.h"

namespace blobtex {

double SumBlend::Value(const Vec3& p) const noexcept {
    double f = 0;  // eq. 1
    for (const auto& c : children_) f += c->Value(p);
    return f;
}

FieldSample SumBlend::Sample(const Vec3& p) const noexcept {
    FieldSample sum;
    for (const auto& c : children_) {
        const FieldSample s = c->Sample(p);
        sum.value += s.value;
        sum.gradient += s.gradient;
    }
    return sum;
}

void SumBlend::AccumulateWeights(const Vec3& p, double scale,
                                 std::vector<PrimitiveWeight>& out) const {
    // eq. 3 (corrected): shares c_i f_i / Σ c_j f_j, over positive contributions.
    std::vector<SumTerm> terms;
    ForEachSumTerm(*this, OpenSpaceChanges::Yes, [&](const SumTerm& t) { terms.push_back(t); });
    std::vector<double> v(terms.size());
    std::vector<Vec3> local(terms.size());
    for (size_t i = 0; i < terms.size(); ++i) {
        local[i] = terms[i].ToTerm(p);
        v[i] = terms[i].node->Value(local[i]);
    }
    GiveEq3Shares(v.data(), v.size(), scale, [&](size_t i, double share) {
        terms[i].node->AccumulateWeights(local[i], share, out);
    });
}

RegionBound SumBlend::Bound(const Ball& region) const noexcept {
    RegionBound sum{Interval(0), 0};
    for (const auto& c : children_) {
        const RegionBound b = c->Bound(region);
        sum.value += b.value;
        sum.lipschitz += b.lipschitz;
    }
    return sum;
}

RegionBound SumBlend::BoundAlong(const Vec3& a, const Vec3& b) const noexcept {
    RegionBound sum{Interval(0), 0};
    for (const auto& c : children_) {
        const RegionBound cb = c->BoundAlong(a, b);
        sum.value += cb.value;
        sum.lipschitz += cb.lipschitz;
    }
    return sum;
}

RegionBound SumBlend::BoundNear(const Vec3& a, const Vec3& b, double radius) const noexcept {
    RegionBound sum{Interval(0), 0};
    for (const auto& c : children_) {
        const RegionBound cb = c->BoundNear(a, b, radius);
        sum.value += cb.value;
        sum.lipschitz += cb.lipschitz;
    }
    return sum;
}

const NodeType& SumBlend::Description() {
    static const NodeType type{
        .name = "blend",
        .summary = "the sum of its children's fields, Σ F_i (eq. 1)",
        .keys = {{"children", KeyKind::Children, true, "the nodes blended", ""},
                 // Read by the scene parser before the children, which it builds with their
                 // supports scaled (docs/scene-format.md, *How wide a blend is*).
                 {"width", KeyKind::Positive, false,
                  "how far the blend reaches, about the lone surfaces (which stay put): scales "
                  "every primitive's support below it by x + W(1 − x), x its surface's fraction "
                  "of R, and its strength to keep that surface",
                  "1"}},
        .listForm = true,
        .build = [](NodeArgs& a) -> std::unique_ptr<Node> {
            return std::make_unique<SumBlend>(a.TakeChildren("children"));
        }};
    return type;
}

}  // namespace blobtex
