#include "blobtex/io/povray_export.h"

#include <cmath>
#include <sstream>

#include "blobtex/blobtree/primitive.h"
#include "blobtex/blobtree/sum_terms.h"
#include "blobtex/math/frame.h"

namespace blobtex {

namespace {

std::string Pov(const Vec3& v) {  // left-handed
    std::ostringstream s;
    s.precision(10);
    s << "<" << v.x << ", " << v.y << ", " << -v.z << ">";
    return s.str();
}

constexpr const char* Finish = "finish { ambient 0.15 diffuse 1 specular 0.3 }";

// An image-mapped texture for a component, in the component's own mapping: spherical about a
// point's centre; cylindrical (`once`) along a line from pole to pole of its lone surface.
std::string ImageMap(const Primitive& prim, const CapsuleForm& l, const std::string& png,
                     double iso) {
    std::ostringstream t;
    t.precision(10);
    t << " texture { pigment { image_map { png \"" << png << "\" ";
    if (l.IsPoint()) {
        // POV-Ray's u runs the other way round the y axis from ours and starts half a turn
        // away: mirrored in z, it matches.
        t << "map_type 1 interpolate 2 } scale <1, 1, -1> translate " << Pov(l.from);
    } else {
        const double r = prim.SurfaceDistance(iso, l.radius);
        const Vec3 y = glm::normalize(l.to - l.from);
        const Vec3 x = SeamPerpendicular(y, prim.GetAttributes().mapping.seam);
        const Vec3 z = glm::cross(x, y);
        const double height = glm::length(l.to - l.from) + 2 * r;
        // POV-Ray's cylindrical map spans local y in [0, 1]: its rows are the images of the
        // local axes (left-handed: z negated), then the translation.
        const auto row = [](const Vec3& v) {
            std::ostringstream o;
            o.precision(10);
            o << v.x << ", " << v.y << ", " << -v.z;
            return o.str();
        };
        // z not negated: POV-Ray's u runs the other way round the axis from ours and starts
        // half a turn away; mirrored in z, it matches.
        t << "map_type 2 once interpolate 2 } matrix <" << row(x) << ", " << row(height * y) << ", "
          << row(z) << ", " << row(l.from - r * y) << ">";
    }
    t << " } " << Finish << " }";
    return t.str();
}

// One blob component per term of the model's sum.
void Component(const Node& n, const std::map<std::string, std::string>* images, double iso,
               std::ostringstream& out) {
    const Primitive* prim = n.AsPrimitive();
    if (!prim || prim->GetKernel().Name() != "soft")
        throw Error(
            "POV-Ray export: only sums of soft-kernel point and line primitives are supported, not "
            "'" +
            n.Kind() + "'");
    const std::optional<CapsuleForm> capsule = prim->GetSkeleton().Capsule();
    if (!capsule)
        throw Error("POV-Ray export: a '" + prim->Kind() +
                    "' skeleton has no blob component (only point and line do)");
    const Vec3& c = prim->GetAttributes().color;
    std::string pigment = " pigment { color rgb " + Pov(Vec3(c.x, c.y, -c.z)) + " }";
    if (images) {
        const auto it = images->find(prim->GetAttributes().texture);
        if (it != images->end()) pigment = ImageMap(*prim, *capsule, it->second, iso);
    }
    if (capsule->IsPoint()) {
        out << "  sphere { " << Pov(capsule->from) << ", " << capsule->radius << ", "
            << prim->Strength() << pigment << " }\n";
    } else {
        out << "  cylinder { " << Pov(capsule->from) << ", " << Pov(capsule->to) << ", "
            << capsule->radius << ", " << prim->Strength() << pigment << " }\n";
    }
}

}  // namespace

std::string ExportPovRay(const Scene& scene, int width, int height,
                         const std::map<std::string, std::string>* imageFiles) {
    std::ostringstream out;
    out.precision(10);
    const double aspect = static_cast<double>(width) / height;
    // POV-Ray's `angle` is the horizontal field of view.
    const double horizontal =
        2 * std::atan(std::tan(0.5 * scene.camera.fov * Pi / 180) * aspect) * 180 / Pi;
    out << "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n";
    out << "background { color rgb "
        << Pov(Vec3(scene.background.x, scene.background.y, -scene.background.z)) << " }\n";
    out << "camera { perspective location " << Pov(scene.camera.eye) << " look_at "
        << Pov(scene.camera.target) << " sky " << Pov(scene.camera.up) << " right x*" << aspect
        << " up y angle " << horizontal << " }\n";
    // POV-Ray's lights do not fade either; its ambient is the finish's, so ambient lights stay.
    for (const Light& l : scene.lights) {
        if (l.type == LightType::Ambient) continue;
        const Vec3 c = l.intensity * l.color;
        const bool parallel = l.type == LightType::Directional;
        const Vec3 at = parallel ? -1e6 * glm::normalize(l.direction) : l.position;
        out << "light_source { " << Pov(at) << " color rgb " << Pov(Vec3(c.x, c.y, -c.z))
            << (parallel ? " parallel point_at <0, 0, 0>" : "") << " }\n";
    }
    if (scene.iso != 0.5) throw Error("POV-Ray export: the equivalence needs iso 0.5");
    out << "blob {\n  threshold 0.5625\n";
    ForEachSumTerm(*scene.model, OpenSpaceChanges::No,
                   [&](const SumTerm& t) { Component(*t.node, imageFiles, scene.iso, out); });
    out << "  " << Finish << "\n}\n";
    return out.str();
}

}  // namespace blobtex
