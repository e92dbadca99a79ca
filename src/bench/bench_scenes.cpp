#include "blobtex/bench/bench_scenes.h"

#include <cmath>

#include "blobtex/blobtree/sum_blend.h"
#include "blobtex/math/rng.h"
#include "blobtex/skeleton/point.h"

namespace blobtex {

Scene RandomPointsScene(size_t count, double density, uint64_t seed) {
    Scene scene;
    scene.source = "<bench:points-" + std::to_string(count) + ">";
    const double side = std::cbrt(static_cast<double>(count) / density);
    Pcg32 rng(seed);
    std::vector<std::unique_ptr<Node>> children;
    for (size_t i = 0; i < count; ++i) {
        const Vec3 c = side * Vec3(rng.Uniform() - 0.5, rng.Uniform() - 0.5, rng.Uniform() - 0.5);
        Attributes a;
        a.color =
            Vec3(0.3 + 0.6 * rng.Uniform(), 0.3 + 0.6 * rng.Uniform(), 0.3 + 0.6 * rng.Uniform());
        auto p = std::make_unique<Primitive>("p" + std::to_string(i),
                                             std::make_unique<PointSkeleton>(c, 1.0),
                                             MakeKernel("soft"), 1.0, a);
        scene.primitives.push_back(p.get());
        children.push_back(std::move(p));
    }
    scene.model = std::make_unique<SumBlend>(std::move(children));
    scene.camera.eye = Vec3(0, 0, 2.0 * side);
    scene.camera.target = Vec3(0);
    scene.camera.fov = 40;
    Light light;
    light.position = Vec3(side, 1.5 * side, 3 * side);
    scene.lights = {light};
    scene.image = {512, 512, 1};
    return scene;
}

}  // namespace blobtex
