// The mesher against the maths: topology (watertight, manifold, oriented, Euler
// characteristic), vertices on the exact surface, analytic normals, determinism, cost that
// grows with area, and the atlas reproducing the vertex colours.
#include "blobtex/mesh/mesher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "blobtex/io/scene.h"
#include "blobtex/mesh/narrow_band.h"

namespace blobtex {
namespace {

Scene SceneOf(const std::string& model, const std::string& extra = "") {
    return ParseScene(extra + "model:\n" + model, "<test>", ".");
}

MeshResult MeshOf(const Scene& scene, double cell, int textureSize = 0, int threads = 0) {
    MeshSettings settings;
    settings.cell = cell;
    settings.textureSize = textureSize;
    settings.threads = threads;
    return BuildMesh(scene, settings);
}

struct Topology {
    bool closed = true;    // every edge in exactly two triangles
    bool oriented = true;  // ... once in each direction
    long eulerCharacteristic = 0;
    size_t components = 0;
};

Topology TopologyOf(const SurfaceMesh& mesh) {
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    for (const auto& t : mesh.triangles)
        for (int c = 0; c < 3; ++c) ++directed[{t[c], t[(c + 1) % 3]}];
    Topology out;
    std::set<std::pair<uint32_t, uint32_t>> edges;
    for (const auto& [e, count] : directed) {
        const auto reverse = directed.find({e.second, e.first});
        if (count != 1) out.oriented = false;
        if (reverse == directed.end())
            out.closed = false;
        else if (reverse->second != 1)
            out.oriented = false;
        edges.insert({std::min(e.first, e.second), std::max(e.first, e.second)});
    }
    // Components by union-find over the edges.
    std::vector<uint32_t> parent(mesh.positions.size());
    for (uint32_t i = 0; i < parent.size(); ++i) parent[i] = i;
    const auto find = [&](uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    };
    for (const auto& [a, b] : edges) parent[find(a)] = find(b);
    std::set<uint32_t> roots;
    for (const auto& t : mesh.triangles) roots.insert(find(t[0]));
    out.components = roots.size();
    std::set<uint32_t> used;
    for (const auto& t : mesh.triangles) used.insert(t.begin(), t.end());
    out.eulerCharacteristic = static_cast<long>(used.size()) - static_cast<long>(edges.size()) +
                              static_cast<long>(mesh.triangles.size());
    return out;
}

// The root r of F(r) = T for a lone soft-object point of support R: the kernel's own formula
// (eq. 2) solved by bisection, independent of the mesher.
double LonePointRadius(double R, double iso) {
    const auto kernel = [&](double r) {
        const double s = r * r / (R * R);
        return 1 - 4.0 / 9 * s * s * s + 17.0 / 9 * s * s - 22.0 / 9 * s;
    };
    double lo = 0, hi = R;
    for (int i = 0; i < 200; ++i) {
        const double m = 0.5 * (lo + hi);
        (kernel(m) > iso ? lo : hi) = m;
    }
    return 0.5 * (lo + hi);
}

void ExpectAllFinite(const SurfaceMesh& mesh) {
    for (size_t v = 0; v < mesh.positions.size(); ++v)
        for (int k = 0; k < 3; ++k) {
            ASSERT_TRUE(std::isfinite(mesh.positions[v][k])) << v;
            ASSERT_TRUE(std::isfinite(mesh.normals[v][k])) << v;
            ASSERT_TRUE(std::isfinite(mesh.colors[v][k])) << v;
        }
}

// Every vertex within 1e-6 cells of F = T to first order: |F − T| ≤ 1e-6 h |∇F|.
void ExpectOnSurface(const Scene& scene, const SurfaceMesh& mesh, double cell) {
    const CompiledField field(*scene.model, scene.iso);
    for (const Vec3& p : mesh.positions) {
        const FieldSample s = field.Sample(p);
        ASSERT_LE(std::abs(s.value - scene.iso), 1e-6 * cell * glm::length(s.gradient) + 1e-12)
            << p.x << " " << p.y << " " << p.z;
    }
}

TEST(Mesher, LonePointIsAClosedSphereOnTheKernelsRadius) {
    const Scene scene =
        SceneOf("  point: {center: [0.1, -0.2, 0.3], radius: 1, color: [1, 0, 0]}\n");
    const double cell = 0.05;
    const MeshResult r = MeshOf(scene, cell);
    const SurfaceMesh& mesh = r.mesh;
    ASSERT_GT(mesh.triangles.size(), 1000u);
    ExpectAllFinite(mesh);
    const Topology t = TopologyOf(mesh);
    EXPECT_TRUE(t.closed);
    EXPECT_TRUE(t.oriented);
    EXPECT_EQ(t.components, 1u);
    EXPECT_EQ(t.eulerCharacteristic, 2);
    const double radius = LonePointRadius(1, 0.5);
    const Vec3 centre(0.1, -0.2, 0.3);
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        const Vec3 d = mesh.positions[v] - centre;
        ASSERT_NEAR(glm::length(d), radius, 1e-6 * cell) << v;
        // The analytic normal is the sphere's: outward and radial.
        ASSERT_NEAR(glm::dot(Vec3(mesh.normals[v]), glm::normalize(d)), 1.0, 1e-6) << v;  // float
    }
    EXPECT_EQ(r.stats.verticesUnconverged, 0u);
    EXPECT_LE(r.stats.maxResidualCells, 1e-6);
    // Face normals (from the winding) point the way of their vertices' normals.
    for (const auto& tri : mesh.triangles) {
        const Vec3 n = glm::cross(mesh.positions[tri[1]] - mesh.positions[tri[0]],
                                  mesh.positions[tri[2]] - mesh.positions[tri[0]]);
        const Vec3 vn(mesh.normals[tri[0]] + mesh.normals[tri[1]] + mesh.normals[tri[2]]);
        ASSERT_GT(glm::dot(glm::normalize(n), glm::normalize(vn)), 0.9);
    }
}

TEST(Mesher, BlendOfTwoPointsIsOneSphereAndTwoApartAreTwo) {
    const MeshResult blend = MeshOf(SceneOf("  blend:\n"
                                            "    - point: {center: [-0.45, 0, 0], radius: 1}\n"
                                            "    - point: {center: [0.45, 0, 0], radius: 1}\n"),
                                    0.04);
    Topology t = TopologyOf(blend.mesh);
    EXPECT_TRUE(t.closed && t.oriented);
    EXPECT_EQ(t.components, 1u);
    EXPECT_EQ(t.eulerCharacteristic, 2);
    const MeshResult apart = MeshOf(SceneOf("  blend:\n"
                                            "    - point: {center: [-1.5, 0, 0], radius: 1}\n"
                                            "    - point: {center: [1.5, 0, 0], radius: 1}\n"),
                                    0.04);
    t = TopologyOf(apart.mesh);
    EXPECT_TRUE(t.closed && t.oriented);
    EXPECT_EQ(t.components, 2u);
    EXPECT_EQ(t.eulerCharacteristic, 4);
}

TEST(Mesher, CircleIsATorus) {
    const MeshResult r = MeshOf(
        SceneOf(
            "  circle: {center: [0, 0, 0], normal: [0, 1, 0], circle_radius: 1, radius: 0.6}\n"),
        0.03);
    const Topology t = TopologyOf(r.mesh);
    EXPECT_TRUE(t.closed && t.oriented);
    EXPECT_EQ(t.components, 1u);
    EXPECT_EQ(t.eulerCharacteristic, 0);
    // On the torus of tube radius ρ around the unit circle: ρ is the lone point's radius
    // (the circle's field is the kernel of the distance to the circle).
    const double rho = LonePointRadius(0.6, 0.5);
    for (const Vec3& p : r.mesh.positions) {
        const double ring = std::hypot(p.x, p.z);
        ASSERT_NEAR(std::hypot(ring - 1, p.y), rho, 1e-6 * 0.03);
    }
}

TEST(Mesher, CsgDifferenceIsClosedWithVerticesOnTheSurface) {
    const Scene scene = SceneOf(
        "  difference:\n"
        "    - point: {center: [0, 0, 0], radius: 1}\n"
        "    - point: {center: [0.5, 0, 0], radius: 0.8}\n");
    const double cell = 0.02;
    const MeshResult r = MeshOf(scene, cell);
    ExpectAllFinite(r.mesh);
    const Topology t = TopologyOf(r.mesh);
    EXPECT_TRUE(t.closed && t.oriented);
    EXPECT_EQ(t.eulerCharacteristic, 2);
    ExpectOnSurface(scene, r.mesh, cell);
}

// A tube thinner than a cell: the lattice sees it only here and there and puts some vertices
// beside it, where even its gradient line misses the surface; each still ends on F = T (the
// search around the vertex).
TEST(Mesher, UnderResolvedFeaturesStillHaveTheirVerticesOnTheSurface) {
    const Scene scene = SceneOf(
        "  blend:\n"
        "    - point: {center: [0, 0, 0], radius: 1}\n"
        "    - line: {from: [0.3, 0.1, 0.05], to: [1.4, 0.7, 0.3], radius: 0.03}\n");
    const double cell = 0.05;  // a lattice on which one vertex lands beside the tube
    const MeshResult r = MeshOf(scene, cell);
    EXPECT_GT(r.stats.verticesBisected, 0u);  // the guards were needed
    EXPECT_EQ(r.stats.verticesUnconverged, 0u);
    ExpectOnSurface(scene, r.mesh, cell);
}

// --sharp puts the vertices of a CSG crease on it: a sphere minus another meets it on a circle
// (the intersection of the two iso spheres, in closed form); the vertices near it lie much
// closer to it than the projected ones, which land on either sphere beside it.
TEST(Mesher, SharpPutsCreaseVerticesOnTheCrease) {
    const Scene scene = SceneOf(
        "  difference:\n"
        "    - point: {center: [0, 0, 0], radius: 1}\n"
        "    - point: {center: [0.5, 0, 0], radius: 0.8}\n");
    const double rA = LonePointRadius(1, 0.5), rB = LonePointRadius(0.8, 0.5), d = 0.5;
    const double x0 = (rA * rA - rB * rB + d * d) / (2 * d), rho = std::sqrt(rA * rA - x0 * x0);
    const auto toCircle = [&](const Vec3& p) {
        return std::hypot(p.x - x0, std::hypot(p.y, p.z) - rho);
    };
    const double cell = 0.02;
    for (bool sharp : {false, true}) {
        MeshSettings settings;
        settings.cell = cell;
        settings.textureSize = 0;
        settings.sharp = sharp;
        const MeshResult r = BuildMesh(scene, settings);
        const Topology t = TopologyOf(r.mesh);
        EXPECT_TRUE(t.closed && t.oriented) << sharp;
        // The vertices nearest the circle: for each angle around it, the closest one.
        std::vector<double> nearest(72, std::numeric_limits<double>::infinity());
        for (const Vec3& p : r.mesh.positions) {
            const double angle = std::atan2(p.z, p.y) + Pi;
            size_t bin = std::min<size_t>(71, static_cast<size_t>(angle / (2 * Pi) * 72));
            nearest[bin] = std::min(nearest[bin], toCircle(p));
        }
        double worst = 0;
        for (double x : nearest) worst = std::max(worst, x);
        if (sharp) {
            EXPECT_GT(r.stats.creaseVertices, 100u);
            EXPECT_LT(worst, 0.05 * cell);  // measured: 0.037 cells
        } else {
            EXPECT_GT(worst, 0.1 * cell);  // without it, the crease is cut off (0.76 cells)
        }
    }
}

TEST(Mesher, TheSameBytesForAnyThreadCount) {
    const Scene scene = ParseScene(
        "textures: {checker: {procedural: checker, cells: [8, 8]}}\n"
        "model:\n  blend:\n"
        "    - point: {center: [-0.4, 0, 0], radius: 1, texture: checker}\n"
        "    - line: {from: [0.2, -0.5, 0], to: [0.4, 0.6, 0.2], radius: 0.7, color: [0, 0, 1]}\n",
        "<test>", ".");
    const MeshResult one = MeshOf(scene, 0.05, 512, 1);
    const MeshResult two = MeshOf(scene, 0.05, 512, 2);
    ASSERT_EQ(one.mesh.positions.size(), two.mesh.positions.size());
    EXPECT_EQ(one.mesh.positions, two.mesh.positions);
    EXPECT_EQ(one.mesh.normals, two.mesh.normals);
    EXPECT_EQ(one.mesh.colors, two.mesh.colors);
    EXPECT_EQ(one.mesh.triangles, two.mesh.triangles);
    EXPECT_EQ(one.mesh.atlas.rgb, two.mesh.atlas.rgb);
}

// The band holds the cells near the surface only: halving the cell multiplies the points it
// stores by about 4 (area), not 8 (volume).
TEST(Mesher, BandGrowsWithAreaNotVolume) {
    const Scene scene = SceneOf(
        "  blend:\n"
        "    - point: {center: [-0.4, 0, 0], radius: 1}\n"
        "    - point: {center: [0.5, 0.2, 0], radius: 0.8}\n");
    const CompiledField field(*scene.model, scene.iso);
    NarrowBandStats coarse, fine;
    PolygonizeNarrowBand(field, 0.02, &coarse);
    PolygonizeNarrowBand(field, 0.01, &fine);
    const double ratio = static_cast<double>(fine.voxelsActive) / coarse.voxelsActive;
    EXPECT_GT(ratio, 3.0);
    EXPECT_LT(ratio, 5.0);
}

// An atlas texel block sampled bilinearly at a vertex's corner (u, v) gives back the vertex's
// colour where the colour varies smoothly (here: two coloured primitives blending, no texture).
TEST(Mesher, AtlasReproducesVertexColours) {
    const Scene scene = SceneOf(
        "  blend:\n"
        "    - point: {center: [-0.4, 0, 0], radius: 1, color: [1, 0, 0]}\n"
        "    - point: {center: [0.5, 0, 0], radius: 1, color: [0, 0, 1]}\n");
    const MeshResult r = MeshOf(scene, 0.08, 1024);
    const TextureAtlas& atlas = r.mesh.atlas;
    ASSERT_GT(atlas.size, 0);
    ASSERT_EQ(atlas.cornerUv.size(), 3 * r.mesh.triangles.size());
    const auto texel = [&](int x, int y, int k) {
        return atlas.rgb[(static_cast<size_t>(y) * atlas.size + x) * 3 + k];
    };
    double worst = 0;
    for (size_t t = 0; t < r.mesh.triangles.size(); ++t)
        for (int c = 0; c < 3; ++c) {
            const auto& uv = atlas.cornerUv[3 * t + c];
            // Bilinear filtering at (u, v), texel centres at (i + 0.5) / size.
            const double x = uv[0] * atlas.size - 0.5, y = uv[1] * atlas.size - 0.5;
            const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
            const double fx = x - x0, fy = y - y0;
            ASSERT_GE(x0, 0);
            ASSERT_LT(x0 + 1, atlas.size);
            for (int k = 0; k < 3; ++k) {
                const double sample =
                    (1 - fx) * (1 - fy) * texel(x0, y0, k) + fx * (1 - fy) * texel(x0 + 1, y0, k) +
                    (1 - fx) * fy * texel(x0, y0 + 1, k) + fx * fy * texel(x0 + 1, y0 + 1, k);
                worst =
                    std::max(worst, std::abs(sample - r.mesh.colors[r.mesh.triangles[t][c]][k]));
            }
        }
    EXPECT_LE(worst, 1.0 / 255);
}

TEST(Mesher, NoSurfaceAndHugeLatticesAreErrors) {
    Scene none = SceneOf("  point: {center: [0, 0, 0], radius: 1}\n", "iso: 1.5\n");
    EXPECT_THROW(MeshOf(none, 0.05), Error);
    const Scene one = SceneOf("  point: {center: [0, 0, 0], radius: 1}\n");
    EXPECT_THROW(MeshOf(one, 2.0 / (MaxCellsAcross + 10)), Error);
}

}  // namespace
}  // namespace blobtex
