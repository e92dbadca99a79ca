#include "blobtex/blobtree/primitive_sampler.h"

#include "blobtex/blobtree/sum_blend.h"
#include "blobtex/skeleton/line.h"
#include "blobtex/skeleton/point.h"

namespace blobtex {

PrimitiveSampler::PrimitiveSampler(const Primitive& primitive) : primitive_(&primitive) {
    if (!primitive.GetKernel().CubicProfile(k_)) return;  // Kind::Other
    const Skeleton& s = primitive.GetSkeleton();
    const double R = s.MaxSupportRadius();
    radius_ = R;
    invRSq_ = 1 / (R * R);
    strength_ = primitive.Strength();
    if (const auto* p = dynamic_cast<const PointSkeleton*>(&s)) {
        kind_ = Kind::Point;
        a_ = p->Center();
    } else if (const auto* l = dynamic_cast<const LineSkeleton*>(&s)) {
        kind_ = Kind::Line;
        a_ = l->From();
        ab_ = l->To() - l->From();
        invAbLengthSq_ = 1 / glm::dot(ab_, ab_);
    }
}

namespace {
void CollectTerms(const Node& n, std::vector<PrimitiveSampler>& out, bool& exact) {
    if (const auto* p = dynamic_cast<const Primitive*>(&n)) {
        out.emplace_back(*p);
    } else if (dynamic_cast<const SumBlend*>(&n)) {
        n.ForEachChild([&](const Node& c) { CollectTerms(c, out, exact); });
    } else {
        exact = false;
    }
}
}  // namespace

NodeSampler::NodeSampler(const Node& node) : node_(&node) {
    CollectTerms(node, terms_, inline_);
    if (!inline_) terms_.clear();
    for (const PrimitiveSampler& t : terms_) uncounted_ += t.Inline();
}

}  // namespace blobtex
