#include "blobtex/attrib/attribute.h"

#include "blobtex/blobtree/primitive.h"

namespace blobtex {

std::vector<PrimitiveWeight> AttributeWeights(const Node& root, const Vec3& p) {
    std::vector<PrimitiveWeight> weights;
    root.AccumulateWeights(p, 1.0, weights);
    return weights;
}

Attributes InterpolateAttributes(const std::vector<PrimitiveWeight>& weights) {
    if (weights.empty()) return {};
    Attributes a;
    a.color = Vec3(0);
    a.specular = a.roughness = a.metallic = a.reflection = 0;
    a.emission = Vec3(0);
    for (const PrimitiveWeight& w : weights) {  // eq. 3
        const Attributes& ai = w.primitive->GetAttributes();
        a.color += w.weight * ai.color;
        a.specular += w.weight * ai.specular;
        a.roughness += w.weight * ai.roughness;
        a.metallic += w.weight * ai.metallic;
        a.emission += w.weight * ai.emission;
        a.reflection += w.weight * ai.reflection;
    }
    return a;
}

}  // namespace blobtex
