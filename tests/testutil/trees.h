// BlobTrees built in code, for the tests of the modules below the scene parser (blobtree and
// down must not depend on io): primitives with the parser's defaults, and a Model that keeps
// the tree with its primitives in construction order, as a parsed scene would.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "blobtex/blobtree/primitive.h"
#include "blobtex/blobtree/sum_blend.h"
#include "blobtex/field/kernel.h"
#include "blobtex/skeleton/cone.h"
#include "blobtex/skeleton/line.h"
#include "blobtex/skeleton/point.h"

namespace blobtex::test {

struct Look {
    double strength = 1;
    std::string kernel = "soft";
    double blobbiness = 4;
};

inline std::unique_ptr<Node> MakePrimitive(const std::string& name, std::unique_ptr<Skeleton> s,
                                           const Look& look) {
    return std::make_unique<Primitive>(name, std::move(s), MakeKernel(look.kernel, look.blobbiness),
                                       look.strength, Attributes{});
}
inline std::unique_ptr<Node> Point(const Vec3& c, double R, const Look& look = {}) {
    return MakePrimitive("point", std::make_unique<PointSkeleton>(c, R), look);
}
inline std::unique_ptr<Node> Line(const Vec3& a, const Vec3& b, double R, const Look& look = {}) {
    return MakePrimitive("line", std::make_unique<LineSkeleton>(a, b, R), look);
}
inline std::unique_ptr<Node> Cone(const Vec3& a, const Vec3& b, double r0, double r1,
                                  const Look& look = {}) {
    return MakePrimitive("cone", std::make_unique<ConeSkeleton>(a, b, r0, r1), look);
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
