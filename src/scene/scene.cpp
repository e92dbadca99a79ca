#include "blobtex/scene/scene.h"

namespace blobtex {

AuxiliaryMapping AuxiliaryMappingOf(const Scene& scene, AuxiliaryWeight weight) {
    AuxiliaryMapping a;
    a.global = scene.auxiliary.surface;
    if (!scene.auxiliary.texture.empty())
        a.globalTexture = &scene.textures.at(scene.auxiliary.texture);
    a.weight = weight;
    a.regions = scene.regions;
    return a;
}

}  // namespace blobtex
