// Lights as the shader samples them. A light without size gives the same sample whatever
// (u1, u2); one with size (a point or spot with a radius, a directional light with an angle,
// an area light) gives a position on it from (u1, u2) in [0, 1)², so that averaging over a
// pixel's stratified samples gives soft shadows within the pixel's sample budget.
//
// Each light's irradiance on a surface with unit normal n, when nothing is in the way (the
// closed forms the tests check; lights do not fade with distance):
// - point, spot inside its cone: E = I · max(0, n·l);
// - directional with angular diameter α, fully above the surface's horizon:
//   E = I · (n·a) · (1 + cos(α/2)) / 2, a the unit direction towards the light;
// - area: E = I · mean over the rectangle of max(0, n·l) · max(0, −l·facing);
// - ambient: E = I · lerp(ground_color, color, (1 + n_y)/2), n_y the normal's height.
#pragma once

#include <optional>

#include "blobtex/scene/lighting.h"

namespace blobtex {

struct LightSample {
    Vec3 direction;       // unit, from the shading point towards the light
    double distance = 0;  // to the sampled point of the light; infinity for directional
    Vec3 radiance{0};  // colour · intensity · the emitter's own factor (spot cone, area facing)
};

// The light seen from p through the sample (u1, u2); nothing if it cannot light p (p behind
// an area light, outside a spot's cone). Not for ambient lights.
std::optional<LightSample> SampleLight(const Light& light, const Vec3& p, double u1, double u2);

// An ambient (hemisphere) light's irradiance on a surface with unit normal n.
Vec3 AmbientIrradiance(const Light& light, const Vec3& n);

// A direction about unit n, cosine-weighted, from (u1, u2): for ambient-occlusion rays.
Vec3 CosineWeightedDirection(const Vec3& n, double u1, double u2);

// A direction uniform in solid angle over the cap of directions within acos(cosMax) of unit a,
// from (u1, u2) in [0, 1)² (strata of the square stay compact on the cap).
Vec3 DirectionInCap(const Vec3& a, double cosMax, double u1, double u2);

// The unit direction at angle acos(cosTheta) from unit axis a and azimuth 2π·u.
Vec3 DirectionInCone(const Vec3& a, double cosTheta, double u);

// The area light's rectangle frame: its width along the world x axis made perpendicular to the
// facing direction (world z when they are within 1e-3 of parallel), its height along
// facing × width.
void AreaLightAxes(const Light& light, Vec3& widthAxis, Vec3& heightAxis);

}  // namespace blobtex
