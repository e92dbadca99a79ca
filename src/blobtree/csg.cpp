#include "blobtex/blobtree/csg.h"

#include <algorithm>

#include "blobtex/core/error.h"

namespace blobtex {

namespace {
const char* CsgKind(CsgOp op) {
    switch (op) {
        case CsgOp::Union:
            return "union";
        case CsgOp::Intersection:
            return "intersection";
        case CsgOp::Difference:
            return "difference";
    }
    return "csg";
}
}  // namespace

CsgNode::CsgNode(CsgOp op, std::vector<std::unique_ptr<Node>> children)
    : CompositeNode(CsgKind(op),
                    op == CsgOp::Union          ? NodeRole::Union
                    : op == CsgOp::Intersection ? NodeRole::Intersection
                                                : NodeRole::Difference,
                    std::move(children)),
      op_(op) {
    BLOBTEX_CHECK(!children_.empty());
    BLOBTEX_CHECK(op_ != CsgOp::Difference || children_.size() == 2);
}

size_t CsgNode::ActiveChild(const Vec3& p, bool* negated) const noexcept {
    *negated = false;
    if (op_ == CsgOp::Difference) {
        const double f1 = children_[0]->Value(p), f2 = 1 - children_[1]->Value(p);
        if (f2 < f1) {
            *negated = true;
            return 1;
        }
        return 0;
    }
    size_t best = 0;
    double bestValue = children_[0]->Value(p);
    for (size_t i = 1; i < children_.size(); ++i) {
        const double v = children_[i]->Value(p);
        if (op_ == CsgOp::Union ? v > bestValue : v < bestValue) {
            best = i;
            bestValue = v;
        }
    }
    return best;
}

double CsgNode::Value(const Vec3& p) const noexcept {
    bool negated;
    const size_t i = ActiveChild(p, &negated);
    const double v = children_[i]->Value(p);
    return negated ? 1 - v : v;
}

FieldSample CsgNode::Sample(const Vec3& p) const noexcept {
    bool negated;
    const size_t i = ActiveChild(p, &negated);
    FieldSample s = children_[i]->Sample(p);
    if (negated) {
        s.value = 1 - s.value;
        s.gradient = -s.gradient;
    }
    return s;
}

void CsgNode::AccumulateWeights(const Vec3& p, double scale,
                                std::vector<PrimitiveWeight>& out) const {
    bool negated;
    const size_t i = ActiveChild(p, &negated);
    // Where the subtracted child sets the surface, its own attributes colour the cut.
    children_[i]->AccumulateWeights(p, scale, out);
}

// The children's bounds, combined as their values are: max, min, min(F_1, 1 - F_2); the
// gradient is one child's, so the largest Lipschitz bound holds.
RegionBound CsgNode::Combine(RegionBound r, const RegionBound& c) const noexcept {
    r.value = op_ == CsgOp::Union          ? Max(r.value, c.value)
              : op_ == CsgOp::Intersection ? Min(r.value, c.value)
                                           : Min(r.value, Interval(1) - c.value);
    r.lipschitz = std::max(r.lipschitz, c.lipschitz);
    return r;
}

RegionBound CsgNode::Bound(const Ball& region) const noexcept {
    RegionBound r = children_[0]->Bound(region);
    for (size_t i = 1; i < children_.size(); ++i) r = Combine(r, children_[i]->Bound(region));
    return r;
}

RegionBound CsgNode::BoundAlong(const Vec3& a, const Vec3& b) const noexcept {
    RegionBound r = children_[0]->BoundAlong(a, b);
    for (size_t i = 1; i < children_.size(); ++i) r = Combine(r, children_[i]->BoundAlong(a, b));
    return r;
}

RegionBound CsgNode::BoundNear(const Vec3& a, const Vec3& b, double radius) const noexcept {
    RegionBound r = children_[0]->BoundNear(a, b, radius);
    for (size_t i = 1; i < children_.size(); ++i)
        r = Combine(r, children_[i]->BoundNear(a, b, radius));
    return r;
}

Box CsgNode::SupportBox() const {
    switch (op_) {
        case CsgOp::Union:
            return CompositeNode::SupportBox();
        case CsgOp::Difference:
            return children_[0]->SupportBox();
        case CsgOp::Intersection: {
            Box b = children_[0]->SupportBox();
            for (size_t i = 1; i < children_.size(); ++i)
                b = Intersection(b, children_[i]->SupportBox());
            return b;
        }
    }
    return {};
}

const NodeType& CsgNode::Description(CsgOp op) {
    const auto describe = [](CsgOp kind, std::string summary, std::string meaning) {
        return NodeType{
            .name = CsgKind(kind),
            .summary = std::move(summary),
            .keys = {{"children", KeyKind::Children, true, std::move(meaning), ""}},
            .listForm = true,
            .build = [kind](NodeArgs& a) -> std::unique_ptr<Node> {
                auto children = a.TakeChildren("children");
                if (kind == CsgOp::Difference && children.size() != 2)
                    a.Fail("children",
                           "expected exactly two children in 'difference' (A minus B), got " +
                               std::to_string(children.size()));
                return std::make_unique<CsgNode>(kind, std::move(children));
            }};
    };
    static const NodeType types[] = {
        describe(CsgOp::Union, "the largest of its children's fields, max F_i", "the nodes joined"),
        describe(CsgOp::Intersection, "the smallest of its children's fields, min F_i",
                 "the nodes intersected"),
        describe(CsgOp::Difference,
                 "the first child minus the second, min(F_1, 1 − F_2): inside where F_1 > T and "
                 "F_2 < 1 − T, so B's own surface is cut away exactly at the default iso 0.5 "
                 "(at another iso, B is cut at its F = 1 − T, a little larger or smaller)",
                 "exactly two nodes, A and B of A minus B")};
    return types[static_cast<int>(op)];
}

}  // namespace blobtex
