#include "blobtex/attrib/texture_mapper.h"

namespace blobtex {

const char* MappingMethodName(MappingMethod m) {
    switch (m) {
        case MappingMethod::ClosedForm:
            return "closed-form";
        case MappingMethod::Trajectory:
            return "trajectory";
        case MappingMethod::Fallback:
            return "fallback";
    }
    return "?";
}

TextureMapper::TextureMapper(const std::vector<const Primitive*>& primitives,
                             const std::map<std::string, TextureSpec>& textures, double iso,
                             MappingMode mode)
    : mode_(mode) {
    for (const Primitive* p : primitives) {
        Entry e;
        e.parametrization = MakeParametrization(*p, iso);
        const std::string& name = p->GetAttributes().texture;
        if (!name.empty()) e.texture = &textures.at(name);
        entries_.emplace(p, std::move(e));
    }
}

PrimitiveMapping TextureMapper::Map(const PrimitiveWeight& w) const {
    PrimitiveMapping m;
    const Vec3& p = w.localPoint;
    m.uv = Find(w.primitive).parametrization->Map(p);
    // The straight path's end: the radial projection onto C's L = 0 surface (r = R).
    const SkeletonQuery q = w.primitive->GetSkeleton().Closest(p);
    m.end = q.distance > 0 ? q.closest + (q.supportRadius / q.distance) * (p - q.closest) : p;
    return m;
}

Vec3 TextureMapper::Color(const std::vector<PrimitiveWeight>& weights) const {
    Vec3 color(0);
    for (const PrimitiveWeight& w : weights) {  // eq. 3 over looked-up colours
        const Attributes& a = w.primitive->GetAttributes();
        Vec3 c = a.color;
        const TextureSpec* tex = Find(w.primitive).texture;
        if (mode_ != MappingMode::None && tex) {
            const Vec3 t = SampleTexture(*tex, Map(w).uv);
            c = a.modulate ? c * t : t;
        }
        color += w.weight * c;
    }
    return color;
}

}  // namespace blobtex
