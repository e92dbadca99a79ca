#include "blobtex/query/point_report.h"

#include <vector>

#include "blobtex/attrib/attribute.h"

namespace blobtex {

namespace {
nlohmann::ordered_json Json(const Vec3& v) {
    return nlohmann::ordered_json::array({v.x, v.y, v.z});
}
}  // namespace

nlohmann::ordered_json DescribePoint(const CompiledField& field, const TextureMapper& mapper,
                                     const Vec3& p) {
    nlohmann::ordered_json out;
    std::vector<PrimitiveWeight> weights;
    const FieldSample s =
        field.SampleWithShares(p, weights);  // F, ∇F and the eq.-3 weights in one pass
    out["point"] = Json(p);
    out["field"] = s.value;
    out["gradient"] = Json(s.gradient);
    out["primitives"] = nlohmann::ordered_json::array();
    std::vector<PrimitiveMapping> mappings;
    for (const PrimitiveWeight& w : weights) {
        nlohmann::ordered_json j = {{"name", w.primitive->Name()}, {"weight", w.weight}};
        if (mapper.Mode() != MappingMode::None) {
            const PrimitiveMapping& m = mappings.emplace_back(mapper.Map(w, p));
            j["uv"] = nlohmann::ordered_json::array({m.uv.u, m.uv.v});
            j["method"] = MappingMethodName(m.method);
            const std::string& region = mapper.RegionOf(w.primitive);
            j["region"] =
                region.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(region);
            j["mapping"] = MappingModeName(mapper.ModeOf(w.primitive));
            j["steps"] = m.steps;
            j["end"] = Json(m.end);
        }
        out["primitives"].push_back(j);
    }
    // Coloured from the mappings just reported: each trajectory is traced once.
    const Vec3 color = mapper.Mode() == MappingMode::None ? mapper.Color(weights, p)
                                                          : mapper.Color(weights, mappings);
    out["color"] = weights.empty() ? nlohmann::ordered_json(nullptr) : Json(color);
    return out;
}

}  // namespace blobtex
