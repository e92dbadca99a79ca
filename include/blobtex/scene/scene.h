// A scene: its model (a BlobTree and its primitives), camera, image settings, lights, textures
// and the texture-mapping choices, as every consumer takes it (the renderer, the plots, the
// probes). Reading one from a file is io's job (io/scene.h).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "blobtex/attrib/auxiliary_surface.h"
#include "blobtex/attrib/texture.h"
#include "blobtex/attrib/texture_mapper.h"
#include "blobtex/blobtree/node.h"
#include "blobtex/blobtree/primitive.h"
#include "blobtex/scene/lighting.h"

namespace blobtex {

struct Camera {
    Vec3 eye{0, 0, 8};
    Vec3 target{0, 0, 0};
    Vec3 up{0, 1, 0};
    double fov = 40;  // vertical field of view, degrees
    // Look at the surface's bounds from a three-quarter view instead (render/framing.h); eye
    // and target are then chosen by the renderer.
    bool autoFrame = false;
};

struct ImageSettings {
    int width = 640;
    int height = 480;
    int spp = 4;
};

// The scene's `auxiliary` section: Zonenschein's global surface (Figure 7(a)) and its texture.
struct AuxiliarySpec {
    std::optional<AuxiliarySurface> surface;  // absent: fitted to the model
    std::string texture;                      // a name under `textures`, or empty
};

struct Scene {
    std::string source;  // the file name, or "<builtin:NAME>"
    double iso = 0.5;
    Camera camera;
    ImageSettings image;
    std::vector<Light> lights;
    Vec3 background{0.9, 0.9, 1.0};  // linear RGB; what a miss sees when there is no sky
    std::optional<Sky> sky;
    std::optional<Ground> ground;
    std::map<std::string, TextureSpec> textures;
    AuxiliarySpec auxiliary;
    std::optional<MappingMode> mapping;  // the scene's default for --mapping
    std::unique_ptr<Node> model;
    std::vector<const Primitive*> primitives;  // every primitive of the model, in file order
    // Subtrees with their own `mapping` (or `texture`), innermost first (file order of their
    // ends): each primitive belongs to at most one, its nearest.
    std::vector<MappingRegion> regions;
};

// The scene's auxiliary section and its regions as the texture mapper takes them.
AuxiliaryMapping AuxiliaryMappingOf(const Scene& scene, AuxiliaryWeight weight);

}  // namespace blobtex
