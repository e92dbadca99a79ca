#include "blobtex/render/scene_field.h"

#include <algorithm>

#include "blobtex/blobtree/sum_blend.h"

namespace blobtex {

SceneField::SceneField(const Node& root, double iso) : iso_(iso) {
    Flatten(root);
    std::vector<Box> boxes;
    std::vector<uint32_t> bvhItems;
    std::vector<double> sizes;
    for (uint32_t i = 0; i < items_.size(); ++i) {
        const Box b = items_[i]->SupportBox();
        bounds_.Extend(b);
        if (!b.IsEmpty()) sizes.push_back(2 * b.HalfDiagonal());
        if (items_[i]->VanishesOutsideSupport()) {
            boxes.push_back(b);
        } else {
            alwaysActive_.push_back(i);
            boxes.push_back(Box::Empty());  // never returned by the BVH
        }
    }
    bvh_ = std::make_unique<Bvh>(boxes);
    size_ = bounds_.IsEmpty() ? 1.0 : std::max(2 * bounds_.HalfDiagonal(), 1e-12);
    if (!sizes.empty()) {
        std::nth_element(sizes.begin(), sizes.begin() + static_cast<long>(sizes.size() / 2),
                         sizes.end());
        typicalItemSize_ = sizes[sizes.size() / 2];
    }
    const Ball all = Ball::Bounding(bounds_);
    for (const Node* item : items_) globalLipschitz_ += item->LipschitzBound(all);
}

void SceneField::Flatten(const Node& n) {
    // Nested sums are one sum (eq. 1 is associative); so are the eq. 3 shares.
    if (dynamic_cast<const SumBlend*>(&n)) {
        n.ForEachChild([this](const Node& c) { Flatten(c); });
    } else {
        items_.push_back(&n);
    }
}

double SceneField::Value(const Vec3& p, const std::vector<uint32_t>& active) const noexcept {
    double f = 0;
    for (uint32_t i : active) f += items_[i]->Value(p);
    return f;
}

FieldSample SceneField::Sample(const Vec3& p, const std::vector<uint32_t>& active) const noexcept {
    FieldSample sum;
    for (uint32_t i : active) {
        const FieldSample s = items_[i]->Sample(p);
        sum.value += s.value;
        sum.gradient += s.gradient;
    }
    return sum;
}

RegionBound SceneField::Bound(const Ball& region,
                              const std::vector<uint32_t>& active) const noexcept {
    RegionBound sum;
    for (uint32_t i : active) {
        const RegionBound b = items_[i]->Bound(region);
        sum.value += b.value;
        sum.lipschitz += b.lipschitz;
    }
    return sum;
}

void SceneField::Weights(const Vec3& p, const std::vector<uint32_t>& active,
                         std::vector<PrimitiveWeight>& out) const {
    out.clear();
    double total = 0;
    for (uint32_t i : active) total += std::max(0.0, items_[i]->Value(p));
    if (!(total > 0)) return;
    for (uint32_t i : active) {
        const double v = items_[i]->Value(p);
        if (v > 0) items_[i]->AccumulateWeights(p, v / total, out);
    }
}

}  // namespace blobtex
