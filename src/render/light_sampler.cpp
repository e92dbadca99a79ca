#include "blobtex/render/light_sampler.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace blobtex {

namespace {

// Two unit vectors completing unit a to a right-handed orthonormal frame (Duff et al. 2017).
void Perpendiculars(const Vec3& a, Vec3& b1, Vec3& b2) {
    const double sign = std::copysign(1.0, a.z);
    const double s = -1 / (sign + a.z), t = a.x * a.y * s;
    b1 = Vec3(1 + sign * a.x * a.x * s, sign * t, -sign * a.x);
    b2 = Vec3(t, sign + a.y * a.y * s, -a.y);
}

double Smoothstep(double lo, double hi, double x) {
    const double t = std::clamp((x - lo) / (hi - lo), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

// A point or spot light as a sphere of its radius: a direction uniform in the solid angle the
// sphere subtends from p, and the distance to the sphere's near side along it.
LightSample SampleSphere(const Light& light, const Vec3& p, double u1, double u2) {
    LightSample s;
    const Vec3 toCenter = light.position - p;
    const double d = glm::length(toCenter);
    s.radiance = light.intensity * light.color;
    if (light.radius <= 0 || d <= light.radius) {  // a point, or p inside the sphere
        s.direction = d > 0 ? toCenter / d : Vec3(0, 1, 0);
        s.distance = d;
        return s;
    }
    const Vec3 axis = toCenter / d;
    const double sinMax2 = (light.radius * light.radius) / (d * d);
    const double cosMax = std::sqrt(std::max(0.0, 1 - sinMax2));
    s.direction = DirectionInCap(axis, cosMax, u1, u2);
    const double cosTheta = glm::dot(s.direction, axis);
    const double sin2 = std::max(0.0, 1 - cosTheta * cosTheta);
    s.distance =
        d * cosTheta - std::sqrt(std::max(0.0, light.radius * light.radius - d * d * sin2));
    return s;
}

}  // namespace

Vec3 DirectionInCap(const Vec3& a, double cosMax, double u1, double u2) {
    // Shirley and Chiu's concentric map of the square onto the disc keeps strata compact (a
    // polar map stretches them into slivers); the disc's radius² is the cap's 1 − cos θ
    // fraction, so uniform on the disc is uniform in solid angle.
    const double x = 2 * u1 - 1, y = 2 * u2 - 1;
    double r = 0, phi = 0;
    if (x != 0 || y != 0) {
        if (std::abs(x) > std::abs(y)) {
            r = x;
            phi = (Pi / 4) * (y / x);
        } else {
            r = y;
            phi = Pi / 2 - (Pi / 4) * (x / y);
        }
    }
    const double cosTheta = 1 - r * r * (1 - cosMax);
    return DirectionInCone(a, cosTheta, phi / (2 * Pi) + (r < 0 ? 0.5 : 0));
}

Vec3 DirectionInCone(const Vec3& a, double cosTheta, double u) {
    Vec3 b1, b2;
    Perpendiculars(a, b1, b2);
    const double sinTheta = std::sqrt(std::max(0.0, 1 - cosTheta * cosTheta));
    const double phi = 2 * Pi * u;
    return glm::normalize(cosTheta * a + sinTheta * (std::cos(phi) * b1 + std::sin(phi) * b2));
}

void AreaLightAxes(const Light& light, Vec3& widthAxis, Vec3& heightAxis) {
    const Vec3 facing = glm::normalize(light.direction);
    Vec3 x(1, 0, 0);
    if (std::abs(glm::dot(x, facing)) > 1 - 1e-3) x = Vec3(0, 0, 1);
    widthAxis = glm::normalize(x - glm::dot(x, facing) * facing);
    heightAxis = glm::cross(facing, widthAxis);
}

std::optional<LightSample> SampleLight(const Light& light, const Vec3& p, double u1, double u2) {
    switch (light.type) {
        case LightType::Point:
            return SampleSphere(light, p, u1, u2);
        case LightType::Spot: {
            LightSample s = SampleSphere(light, p, u1, u2);
            // The cone is judged from the light's centre; its edge fades over the outer tenth
            // of the half-angle, so the lit disc has no aliased rim.
            const Vec3 fromLight = p - light.position;
            const double len = glm::length(fromLight);
            const double cosAxis =
                len > 0 ? glm::dot(fromLight / len, glm::normalize(light.direction)) : 1;
            const double half = 0.5 * light.coneAngle * Pi / 180;
            const double factor = Smoothstep(std::cos(half), std::cos(0.9 * half), cosAxis);
            if (factor <= 0) return std::nullopt;
            s.radiance *= factor;
            return s;
        }
        case LightType::Directional: {
            LightSample s;
            const Vec3 towards = -glm::normalize(light.direction);
            const double half = 0.5 * light.angle * Pi / 180;
            s.direction = half > 0 ? DirectionInCap(towards, std::cos(half), u1, u2) : towards;
            s.distance = std::numeric_limits<double>::infinity();
            s.radiance = light.intensity * light.color;
            return s;
        }
        case LightType::Area: {
            Vec3 w, h;
            AreaLightAxes(light, w, h);
            const Vec3 q =
                light.position + (u1 - 0.5) * light.width * w + (u2 - 0.5) * light.height * h;
            const Vec3 toLight = q - p;
            const double d = glm::length(toLight);
            if (!(d > 0)) return std::nullopt;
            LightSample s;
            s.direction = toLight / d;
            s.distance = d;
            const double facing = -glm::dot(s.direction, glm::normalize(light.direction));
            if (facing <= 0) return std::nullopt;  // p is behind the rectangle
            s.radiance = light.intensity * facing * light.color;
            return s;
        }
        case LightType::Ambient:
            return std::nullopt;
    }
    return std::nullopt;
}

Vec3 AmbientIrradiance(const Light& light, const Vec3& n) {
    const Vec3 below = light.groundColor.x < 0 ? light.color : light.groundColor;
    const double up = 0.5 * (1 + std::clamp(n.y, -1.0, 1.0));
    return light.intensity * (below + up * (light.color - below));
}

Vec3 CosineWeightedDirection(const Vec3& n, double u1, double u2) {
    // Malley's method: a uniform point on the unit disc, lifted onto the hemisphere.
    return DirectionInCone(n, std::sqrt(std::max(0.0, 1 - u1)), u2);
}

}  // namespace blobtex
