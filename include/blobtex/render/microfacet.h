// The specular reflection of surfaces: a GGX (Trowbridge–Reitz) microfacet lobe with the
// height-correlated Smith masking term and Schlick's Fresnel (Walter et al. 2007; Heitz 2014),
// as most production renderers use it. Diffuse reflection is Lambert's.
//
// Scaled as blobtex's lights are: a light of irradiance E (= I·n·l, render/light_sampler.h)
// adds E·albedo for Lambert, i.e. π times the BRDF; so GgxSpecular returns π·f_spec(l, v)·(n·l)
// per unit of light intensity.
#pragma once

#include "blobtex/math/vec.h"

namespace blobtex {

// The GGX normal distribution D(h) for n·h = cosine and α (= roughness²).
double GgxDistribution(double cosine, double alpha) noexcept;

// The height-correlated Smith visibility V = G / (4 (n·l)(n·v)).
double SmithVisibility(double nDotL, double nDotV, double alpha) noexcept;

// π·D·V·F·(n·l) for unit normal n, unit directions v (towards the viewer) and l (towards the
// light), α = roughness², and F0 the reflectance at normal incidence; 0 below either horizon.
Vec3 GgxSpecular(const Vec3& n, const Vec3& v, const Vec3& l, double alpha,
                 const Vec3& f0) noexcept;

// α from a roughness in [0, 1], kept off 0 so that the lobe stays finite (a mirror is
// `reflection`, not roughness 0).
inline double AlphaOfRoughness(double roughness) noexcept {
    const double r = roughness < 0.03 ? 0.03 : roughness;
    return r * r;
}

}  // namespace blobtex
