#include "blobtex/attrib/mapping.h"

namespace blobtex {

std::unique_ptr<Parametrization> MakeParametrization(const Primitive& prim, double iso) {
    const UvOptions& opt = prim.GetAttributes().mapping;
    ParametrizationInputs in;
    in.seam = opt.seam;
    // r: the lone primitive's surface radius where c·f(r; R) = T, or R itself.
    if (opt.capRadius == CapRadius::Surface)
        in.capRadius = [&prim, iso](double R) { return prim.SurfaceDistance(iso, R); };
    return prim.GetSkeleton().MakeParametrization(in);
}

}  // namespace blobtex
