// A primitive: skeleton + kernel + strength c + attributes + a unique name. Its field is
// c·f(r; R) (a term of eq. 1), with f the kernel, r the distance to the skeleton and R the
// support radius there.
#pragma once

#include <cstdint>
#include <memory>

#include "blobtex/blobtree/attributes.h"
#include "blobtex/blobtree/node.h"
#include "blobtex/field/kernel.h"
#include "blobtex/skeleton/skeleton.h"

namespace blobtex {

// Per-thread counts of primitive field evaluations (Value, Sample) and bound evaluations
// (Bound, BoundAlong): the machine-independent cost measure of renders.
struct EvaluationCounters {
    uint64_t fields = 0;
    uint64_t bounds = 0;
};
EvaluationCounters& ThreadEvaluationCounters() noexcept;

class Primitive final : public Node {
  public:
    Primitive(std::string name, std::unique_ptr<Skeleton> skeleton,
              std::shared_ptr<const Kernel> kernel, double strength, Attributes attributes);

    const Primitive* AsPrimitive() const override { return this; }
    double Value(const Vec3& p) const noexcept override;
    FieldSample Sample(const Vec3& p) const noexcept override;
    void AccumulateWeights(const Vec3& p, double scale,
                           std::vector<PrimitiveWeight>& out) const override;
    RegionBound Bound(const Ball& region) const noexcept override;
    RegionBound BoundAlong(const Vec3& a, const Vec3& b) const noexcept override;
    RegionBound BoundNear(const Vec3& a, const Vec3& b, double radius) const noexcept override;
    Box SupportBox() const override { return skeleton_->SupportBox(); }
    bool VanishesOutsideSupport() const override { return true; }
    void ForEachChild(const std::function<void(const Node&)>&) const override {}
    std::unique_ptr<Node> WithChildren(std::vector<std::unique_ptr<Node>>) const override {
        return nullptr;
    }

    const std::string& Name() const { return name_; }
    const Skeleton& GetSkeleton() const { return *skeleton_; }
    const Kernel& GetKernel() const { return *kernel_; }
    double Strength() const { return strength_; }
    const Attributes& GetAttributes() const { return attributes_; }
    // The distance from the skeleton of a lone primitive's surface F = iso (where c·f = T)
    // where the support radius is R.
    double SurfaceDistance(double iso, double R) const;

  private:
    // The interval of distances to the skeleton over the ball: distance is 1-Lipschitz.
    Interval DistanceBound(const Ball& region) const noexcept;
    // f's range and |∇f|'s bound over points at distances d from the skeleton whose support
    // radii and |∇R| are bounded by `radii` (the skeleton's SupportRadiiNear the region).
    Interval ValueOverDistances(Interval d, Interval radii) const noexcept;
    double LipschitzOverDistances(Interval d, const Skeleton::SupportRadii& radii) const noexcept;

    std::string name_;
    std::unique_ptr<Skeleton> skeleton_;
    std::shared_ptr<const Kernel> kernel_;
    double strength_;
    Attributes attributes_;
};

}  // namespace blobtex
