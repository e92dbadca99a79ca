// BlobTrees built in code, for the tests of the modules below the scene parser (blobtree and
// down must not depend on io): primitives with the parser's defaults, every node type with the
// scene format's units (degrees), and a Model that keeps the tree with its primitives in
// construction order, as a parsed scene would.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "blobtex/blobtree/controlled_blend.h"
#include "blobtex/blobtree/csg.h"
#include "blobtex/blobtree/primitive.h"
#include "blobtex/blobtree/ricci_blend.h"
#include "blobtex/blobtree/sum_blend.h"
#include "blobtex/blobtree/transform.h"
#include "blobtex/blobtree/warp.h"
#include "blobtex/field/kernel.h"
#include "blobtex/math/affine.h"
#include "blobtex/skeleton/circle.h"
#include "blobtex/skeleton/cone.h"
#include "blobtex/skeleton/line.h"
#include "blobtex/skeleton/point.h"
#include "blobtex/skeleton/polyline.h"

namespace blobtex::test {

// A primitive's keys other than its skeleton's, with the parser's defaults.
struct Look {
    double strength = 1;
    std::string kernel = "soft";
    double blobbiness = 4;
    std::string name = "";  // the skeleton type's name when empty
    Vec3 color{0.8, 0.8, 0.8};
};

inline std::unique_ptr<Node> MakePrimitive(std::unique_ptr<Skeleton> s, const Look& look) {
    Attributes attributes;
    attributes.color = look.color;
    std::string name = look.name.empty() ? s->TypeName() : look.name;
    return std::make_unique<Primitive>(std::move(name), std::move(s),
                                       MakeKernel(look.kernel, look.blobbiness), look.strength,
                                       attributes);
}
inline std::unique_ptr<Node> Point(const Vec3& c, double R, const Look& look = {}) {
    return MakePrimitive(std::make_unique<PointSkeleton>(c, R), look);
}
inline std::unique_ptr<Node> Line(const Vec3& a, const Vec3& b, double R, const Look& look = {}) {
    return MakePrimitive(std::make_unique<LineSkeleton>(a, b, R), look);
}
inline std::unique_ptr<Node> Cone(const Vec3& a, const Vec3& b, double r0, double r1,
                                  const Look& look = {}) {
    return MakePrimitive(std::make_unique<ConeSkeleton>(a, b, r0, r1), look);
}
inline std::unique_ptr<Node> Circle(const Vec3& center, const Vec3& normal, double circleRadius,
                                    double R, const Look& look = {}) {
    return MakePrimitive(std::make_unique<CircleSkeleton>(center, normal, circleRadius, R), look);
}
inline std::unique_ptr<Node> Polyline(std::vector<Vec3> points, double R, const Look& look = {}) {
    return MakePrimitive(std::make_unique<PolylineSkeleton>(std::move(points), R), look);
}

template <class... Nodes>
std::vector<std::unique_ptr<Node>> Children(Nodes&&... nodes) {
    std::vector<std::unique_ptr<Node>> out;
    (out.push_back(std::forward<Nodes>(nodes)), ...);
    return out;
}
template <class... Nodes>
std::unique_ptr<Node> Blend(Nodes&&... nodes) {
    return std::make_unique<SumBlend>(Children(std::forward<Nodes>(nodes)...));
}
template <class... Nodes>
std::unique_ptr<Node> Ricci(double n, Nodes&&... nodes) {
    return std::make_unique<RicciBlend>(n, Children(std::forward<Nodes>(nodes)...));
}
template <class... Nodes>
std::unique_ptr<Node> Union(Nodes&&... nodes) {
    return std::make_unique<CsgNode>(CsgOp::Union, Children(std::forward<Nodes>(nodes)...));
}
template <class... Nodes>
std::unique_ptr<Node> Intersection(Nodes&&... nodes) {
    return std::make_unique<CsgNode>(CsgOp::Intersection, Children(std::forward<Nodes>(nodes)...));
}
inline std::unique_ptr<Node> Difference(std::unique_ptr<Node> a, std::unique_ptr<Node> b) {
    return std::make_unique<CsgNode>(CsgOp::Difference, Children(std::move(a), std::move(b)));
}
// edges: pairs of child indices.
template <class... Nodes>
std::unique_ptr<Node> Controlled(const std::vector<std::pair<size_t, size_t>>& edges,
                                 Nodes&&... nodes) {
    return std::make_unique<ControlledBlend>(Children(std::forward<Nodes>(nodes)...), edges);
}

// world = translate · rotate(axis, degrees) · scale · local, as the scene's `transform`.
struct Placement {
    Vec3 translate{0};
    Vec3 axis{0, 0, 1};
    double degrees = 0;
    Vec3 scale{1};
};
inline std::unique_ptr<Node> Transform(const Placement& m, std::unique_ptr<Node> child) {
    Affine worldFromLocal;
    worldFromLocal.linear =
        RotationAbout(glm::normalize(m.axis), m.degrees * Pi / 180) *
        Mat3(Vec3(m.scale.x, 0, 0), Vec3(0, m.scale.y, 0), Vec3(0, 0, m.scale.z));
    worldFromLocal.offset = m.translate;
    return std::make_unique<TransformNode>(worldFromLocal, std::move(child));
}
// Warps, with rates in degrees per unit length as in scenes.
inline std::unique_ptr<Node> Twist(double degreesPerUnit, std::unique_ptr<Node> child) {
    return std::make_unique<WarpNode>(std::make_unique<TwistWarp>(degreesPerUnit * Pi / 180),
                                      std::move(child));
}
inline std::unique_ptr<Node> Bend(double degreesPerUnit, std::unique_ptr<Node> child) {
    return std::make_unique<WarpNode>(std::make_unique<BendWarp>(degreesPerUnit * Pi / 180),
                                      std::move(child));
}
inline std::unique_ptr<Node> Taper(double from, double to, double scaleFrom, double scaleTo,
                                   std::unique_ptr<Node> child) {
    return std::make_unique<WarpNode>(std::make_unique<TaperWarp>(from, to, scaleFrom, scaleTo),
                                      std::move(child));
}

// The tree's shape for failure messages: kinds, children in parentheses.
inline std::string Outline(const Node& n) {
    std::string out = n.Kind(), children;
    n.ForEachChild([&](const Node& c) { children += (children.empty() ? "" : " ") + Outline(c); });
    return children.empty() ? out : out + "(" + children + ")";
}

// eq. 3's shares at p, as a consumer gathers them (attrib's AttributeWeights, one layer up).
inline std::vector<PrimitiveWeight> Eq3Weights(const Node& root, const Vec3& p) {
    std::vector<PrimitiveWeight> weights;
    root.AccumulateWeights(p, 1.0, weights);
    return weights;
}

// A tree with its primitives in order (depth first, children in order).
struct Model {
    explicit Model(std::unique_ptr<Node> root) : model(std::move(root)) { Collect(*model); }
    std::unique_ptr<Node> model;
    std::vector<const Primitive*> primitives;
    double iso = 0.5;

  private:
    void Collect(const Node& n) {
        if (const Primitive* p = n.AsPrimitive()) primitives.push_back(p);
        n.ForEachChild([&](const Node& c) { Collect(c); });
    }
};

}  // namespace blobtex::test
