#include "blobtex/io/povray_export.h"

#include <cmath>
#include <sstream>

#include "blobtex/blobtree/sum_blend.h"
#include "blobtex/skeleton/line.h"
#include "blobtex/skeleton/point.h"

namespace blobtex {

namespace {

std::string Pov(const Vec3& v) {  // left-handed
    std::ostringstream s;
    s.precision(10);
    s << "<" << v.x << ", " << v.y << ", " << -v.z << ">";
    return s.str();
}

void Components(const Node& n, std::ostringstream& out) {
    if (dynamic_cast<const SumBlend*>(&n)) {
        n.ForEachChild([&](const Node& c) { Components(c, out); });
        return;
    }
    const auto* prim = dynamic_cast<const Primitive*>(&n);
    if (!prim || prim->GetKernel().Name() != "soft")
        throw Error(
            "POV-Ray export: only sums of soft-kernel point and line primitives are supported, not "
            "'" +
            n.Kind() + "'");
    const Vec3& c = prim->GetAttributes().color;
    const std::string pigment = " pigment { color rgb " + Pov(Vec3(c.x, c.y, -c.z)) + " }";
    if (const auto* p = dynamic_cast<const PointSkeleton*>(&prim->GetSkeleton())) {
        out << "  sphere { " << Pov(p->Center()) << ", " << p->MaxSupportRadius() << ", "
            << prim->Strength() << pigment << " }\n";
    } else if (const auto* l = dynamic_cast<const LineSkeleton*>(&prim->GetSkeleton())) {
        out << "  cylinder { " << Pov(l->From()) << ", " << Pov(l->To()) << ", "
            << l->MaxSupportRadius() << ", " << prim->Strength() << pigment << " }\n";
    } else {
        throw Error("POV-Ray export: unsupported skeleton '" + prim->Kind() + "'");
    }
}

}  // namespace

std::string ExportPovRay(const Scene& scene, int width, int height) {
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
    for (const Light& l : scene.lights)
        out << "light_source { " << Pov(l.position) << " color rgb "
            << Pov(Vec3(l.color.x, l.color.y, -l.color.z)) << " }\n";
    if (scene.iso != 0.5) throw Error("POV-Ray export: the equivalence needs iso 0.5");
    out << "blob {\n  threshold 0.5625\n";
    Components(*scene.model, out);
    out << "  finish { ambient 0.15 diffuse 1 specular 0.3 }\n}\n";
    return out.str();
}

}  // namespace blobtex
