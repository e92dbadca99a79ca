#include "blobtex/bench/node_scenes.h"

#include <cmath>
#include <sstream>

#include "blobtex/math/vec.h"

namespace blobtex {

namespace {

const char* Header =
    "camera: {eye: [0, 0.3, 9], target: [0, 0, 0], fov: 40}\n"
    "lights: [{position: [6, 8, 10]}]\n"
    "image: {width: 640, height: 480, spp: 4}\n";

std::string V(const Vec3& v) {
    std::ostringstream s;
    s.precision(6);
    s << "[" << v.x << ", " << v.y << ", " << v.z << "]";
    return s.str();
}
std::string Num(double x) {
    std::ostringstream s;
    s.precision(6);
    s << x;
    return s.str();
}
std::string PointNode(const Vec3& c, double R) {
    return "{point: {center: " + V(c) + ", radius: " + Num(R) + "}}";
}
std::string LineNode(const Vec3& a, const Vec3& b, double R) {
    return "{line: {from: " + V(a) + ", to: " + V(b) + ", radius: " + Num(R) + "}}";
}
std::string List(const std::vector<std::string>& items) {
    std::string out = "[";
    for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
    return out + "]";
}
std::string Blend(const std::vector<std::string>& items) { return "{blend: " + List(items) + "}"; }
std::string Scene(const std::string& model) {
    return std::string(Header) + "model: " + model + "\n";
}

// Three points in a row and three slanted lines: the primitives most cases use.
std::vector<std::string> ThreePoints() {
    return {PointNode({-1.2, 0, 0}, 1.6), PointNode({0, 0.4, 0}, 1.6), PointNode({1.2, 0, 0}, 1.6)};
}
std::vector<std::string> ThreeLines() {
    return {LineNode({-0.8, -1.8, 0.3}, {0.4, 1.8, 0.3}, 1.0),
            LineNode({0, -1.8, -0.4}, {0, 1.8, -0.4}, 1.0),
            LineNode({0.8, -1.8, 0.2}, {-0.4, 1.8, 0.2}, 1.0)};
}
// Three turns of a narrowing helix through 200 vertices.
std::vector<Vec3> Helix(int n) {
    std::vector<Vec3> h;
    for (int i = 0; i < n; ++i) {
        const double s = static_cast<double>(i) / (n - 1), a = 6 * Pi * s;
        h.emplace_back(2 * std::cos(a) * (1 - 0.3 * s), -2 + 4 * s, 2 * std::sin(a));
    }
    return h;
}
std::string PolylineNode(const std::vector<Vec3>& points, double R, const std::string& extra) {
    std::vector<std::string> vs;
    for (const Vec3& p : points) vs.push_back(V(p));
    return "{polyline: {points: " + List(vs) + ", radius: " + Num(R) + extra + "}}";
}

}  // namespace

std::vector<NodeBenchCase> NodeBenchCases() {
    const std::vector<std::string> points = ThreePoints(), lines = ThreeLines();
    std::vector<std::string> mixed = points;
    mixed.insert(mixed.end(), lines.begin(), lines.begin() + 2);
    const std::vector<std::string> pair = {PointNode({-0.5, 0, 0}, 3.2),
                                           PointNode({0.5, 0, 0}, 3.2)};
    const std::vector<std::string> bitten = {PointNode({0, 0, 0}, 3.2),
                                             PointNode({1, 0.5, 1}, 2.0)};
    const std::vector<Vec3> helix = Helix(200);
    std::vector<std::string> segments;
    for (size_t i = 0; i + 1 < helix.size(); ++i)
        segments.push_back(LineNode(helix[i], helix[i + 1], 0.7));
    std::vector<std::string> ring;
    const Vec3 n = glm::normalize(Vec3(0, 1, 0.3));
    const Vec3 e1(1, 0, 0), e2 = glm::cross(n, e1);
    for (int k = 0; k < 12; ++k) {
        const double a = 2 * Pi * k / 12;
        ring.push_back(PointNode(2.0 * (std::cos(a) * e1 + std::sin(a) * e2), 1.2));
    }
    const std::string lineBlend = Blend(lines);
    return {
        {"union", Scene("{union: " + List(mixed) + "}"), Scene(Blend(mixed))},
        {"intersection", Scene("{intersection: " + List(pair) + "}"), Scene(Blend(pair))},
        {"difference", Scene("{difference: " + List(bitten) + "}"), Scene(Blend(bitten))},
        {"ricci", Scene("{ricci: {n: 2, children: " + List(points) + "}}"), Scene(Blend(points))},
        {"controlled",
         Scene("{controlled: {edges: [[0, 1], [1, 2]], children: " + List(points) + "}}"),
         Scene(Blend(points))},
        {"transform (scale [1.5, 0.4, 1])",
         Scene("{transform: {scale: [1.5, 0.4, 1], child: " + Blend(points) + "}}"),
         Scene(Blend(points))},
        {"twist", Scene("{twist: {rate: 30, child: " + lineBlend + "}}"), Scene(lineBlend)},
        {"bend", Scene("{bend: {rate: 20, child: " + lineBlend + "}}"), Scene(lineBlend)},
        {"taper",
         Scene("{taper: {from: -2, to: 2, scale_from: 1.3, scale_to: 0.6, child: " + lineBlend +
               "}}"),
         Scene(lineBlend)},
        {"polyline (200 points)", Scene(PolylineNode(helix, 0.7, "")), Scene(Blend(segments))},
        {"circle",
         Scene("{circle: {center: [0, 0, 0], normal: " + V(n) +
               ", circle_radius: 2, radius: 1.2}}"),
         Scene(Blend(ring))},
    };
}

std::vector<ArtistBenchScene> ArtistBenchScenes() {
    const std::string textured =
        "textures: {fig7: {file: \"builtin:fig7.png\"}, grid: {procedural: checker, cells: [16, "
        "4]}}\n";
    // A snowman: three balls under ricci, arms, a nose and eyes joined by a union, standing on
    // a ground that is a point squashed to a slab.
    const std::string snowman =
        Scene("{union: [{ricci: {n: 2, children: [" + PointNode({0, -1.6, 0}, 2.4) + ", " +
              PointNode({0, 0, 0}, 1.8) + ", " + PointNode({0, 1.2, 0}, 1.3) + "]}}, " +
              LineNode({0.7, 0.1, 0}, {1.9, 0.7, 0}, 0.3) + ", " +
              LineNode({-0.7, 0.1, 0}, {-1.9, 0.7, 0}, 0.3) + ", " +
              "{cone: {from: [0, 1.25, 0.5], to: [0, 1.2, 1.2], radius_from: 0.3, radius_to: "
              "0.08}}, " +
              PointNode({0.22, 1.45, 0.5}, 0.14) + ", " + PointNode({-0.22, 1.45, 0.5}, 0.14) +
              ", {transform: {translate: [0, -2.6, 0], scale: [1, 0.05, 1], child: " +
              PointNode({0, 0, 0}, 7) + "}}]}");
    // A ring: a circle blended with a poly-line helix of 141 points winding around it, both
    // textured.
    std::vector<Vec3> wind;
    for (int i = 0; i < 141; ++i) {
        const double s = i / 140.0, a = 2 * Pi * s, b = 16 * Pi * s;
        const Vec3 radial(std::cos(a), 0, std::sin(a));
        wind.push_back(2.0 * radial + 0.55 * (std::cos(b) * radial + Vec3(0, std::sin(b), 0)));
    }
    const std::string ring =
        textured +
        Scene(
            "{blend: [{circle: {center: [0, 0, 0], normal: [0, 1, 0.4], circle_radius: 2, "
            "radius: 0.9, texture: fig7}}, " +
            PolylineNode(wind, 0.45, ", texture: grid") + "]}");
    // A cup: the difference of two capsules, a circle for a handle, a bent straw and a twisted
    // blend of three lines as steam.
    const std::string cup = Scene(
        "{union: [{difference: [" + LineNode({0, -1.5, 0}, {0, 0.6, 0}, 2.4) + ", " +
        LineNode({0, -0.9, 0}, {0, 2, 0}, 2.0) +
        "]}, {circle: {center: [1.35, -0.4, 0], normal: [0, 0, 1], circle_radius: 0.55, radius: "
        "0.35}}, {bend: {rate: 25, child: " +
        LineNode({-0.4, -0.5, 0.2}, {-0.4, 2.2, 0.2}, 0.25) +
        "}}, {transform: {translate: [0, 1.8, 0], child: {twist: {rate: 60, child: " +
        Blend({LineNode({0.3, 0, 0}, {0.3, 1.2, 0}, 0.3),
               LineNode({-0.3, 0, 0}, {-0.3, 1.2, 0}, 0.3),
               LineNode({0, 0, 0.3}, {0, 1.2, 0.3}, 0.3)}) +
        "}}}}]}");
    return {{"snowman", "ricci, union, a point scaled [1, 0.05, 1]", snowman, 3},
            {"ring", "a circle blended with a 141-point poly-line, textured", ring, 4},
            {"cup", "difference, circle, bend, twist", cup, 5}};
}

}  // namespace blobtex
