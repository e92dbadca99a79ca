// What lights a scene and what surrounds its model: lights of five kinds, an optional ground
// plane and an optional sky. Lights do not fade with distance (as POV-Ray's by default): a
// light of intensity 1 shining straight onto a white surface makes it white, wherever it is.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "blobtex/attrib/image.h"
#include "blobtex/math/vec.h"
#include "blobtex/skeleton/texture_placement.h"

namespace blobtex {

enum class LightType { Point, Directional, Spot, Area, Ambient };

struct Light {
    LightType type = LightType::Point;
    Vec3 color{1, 1, 1};  // linear RGB
    double intensity = 1;
    Vec3 position{6, 8, 10};  // point, spot, area (the rectangle's centre)
    // directional: the way its light travels; spot: the cone's axis; area: the way the
    // rectangle faces (it lights only that side).
    Vec3 direction{0, -1, 0};
    double radius = 0;             // point, spot: a sphere of this radius, for soft shadows
    double angle = 0;              // directional: angular diameter, degrees (0.53 is the Sun's)
    double coneAngle = 30;         // spot: full opening angle of the cone, degrees
    double width = 1, height = 1;  // area: the rectangle's sides
    Vec3 groundColor{-1};    // ambient: the colour from below (hemisphere light); < 0: `color`
    bool occlusion = false;  // ambient: darkened by ambient-occlusion rays
    double occlusionDistance = 0;  // ambient: how far those rays look; 0: a quarter of the model

    // Whether shading this light takes a sample position (a soft shadow).
    bool IsSoft() const {
        return (type == LightType::Point || type == LightType::Spot) ? radius > 0
               : type == LightType::Directional                      ? angle > 0
                                                                     : type == LightType::Area;
    }
};

// An infinite horizontal plane y = height under the model. It is not part of the field (it
// never blends): it is traced beside the model, shadowed and lit like any surface.
struct Ground {
    double height = 0;
    Vec3 color{0.6, 0.6, 0.6};  // linear RGB
    std::string texture;        // a name under `textures`, looked up at (u, v) = (x, z)
    TexturePlacement placement;
    double reflection = 0;
};

// What rays that leave the scene see, and a light from every direction: a gradient from the
// horizon to the zenith (below the horizon, the horizon's colour), or an equirectangular image
// (longitude across, +y at the top row; the image's centre column looks along −z). It lights
// the scene at `strength` times its radiance (0: it is only seen); it is seen at its own.
struct Sky {
    Vec3 zenith{0.25, 0.45, 0.85};
    Vec3 horizon{0.85, 0.9, 1.0};
    std::shared_ptr<const Image> image;  // the environment, when given a file
    std::string file;
    double strength = 1;
    // What is seen looking along unit direction d (before `strength`).
    Vec3 Radiance(const Vec3& d) const;
};

// Where unit direction d falls in an equirectangular image, (u, v) in [0, 1]², v = 0 at the top
// row (+y), and back.
void EquirectangularUv(const Vec3& d, double& u, double& v);
Vec3 EquirectangularDirection(double u, double v);

}  // namespace blobtex
