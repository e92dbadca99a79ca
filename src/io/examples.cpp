#include "blobtex/io/examples.h"

#include <filesystem>
#include <string>

namespace blobtex {

namespace {

// Figure 7's model: a line skeleton blended with a point skeleton, both with the project's
// texture (examples/textures/fig7.png: a grid, a star and letters, built into the binary).
// (a), (b) and (c) differ only in the mapping; Table 1 (`blobtex bench table1`) renders it.
const char* const Fig7Model =
    R"(iso: 0.5
camera: {eye: [0, -0.4, 8.5], target: [0, -0.4, 0], up: [0, 1, 0], fov: 40}
image: {width: 480, height: 640, spp: 4}
lights: [{position: [6, 8, 10], color: [1, 1, 1]}]
background: [0.955, 0.955, 1]
textures:
  fig7: {file: "builtin:fig7.png"}
model:
  blend:
    - line: {name: arm, from: [0, -2.4, 0], to: [0, -0.2, 0], radius: 1.4, color: [0.931, 0.701, 0.349], texture: fig7}
    - point: {name: ball, center: [0, 1.2, 0], radius: 2.0, color: [0.424, 0.626, 0.931], texture: fig7}
)";

const std::string Fig7a =
    std::string(
        R"(# Figure 7(a): Zonenschein et al. with one auxiliary cylinder around the whole model and one
# texture for it: every shading point flows out along the blended normal field to the cylinder.
# As in the paper, the cylinder surrounds the non-zero portion of the field, along the blend's
# axis (leave `cylinder` out and blobtex fits one the same way).
mapping: zonenschein-global
auxiliary:
  cylinder: {from: [0, -3.8, 0], to: [0, 3.2, 0], radius: 2.0}
  texture: fig7
)") +
    Fig7Model;

const std::string Fig7b =
    std::string(
        R"(# Figure 7(b): Zonenschein et al. with a tight cylinder (a sphere for the point) per
# primitive; a trajectory per primitive for every shading point, colours blended by eq. 3.
mapping: zonenschein-per-primitive
)") +
    Fig7Model;

const std::string Fig7c =
    std::string(
        R"(# Figure 7(c): the paper's method, each primitive's own parametrization and texture, and
# eq.-7 trajectories through the blend. The default scene of `blobtex render` and `check`.
mapping: field
)") +
    Fig7Model;

const char* const Fig2 =
    R"(# Figure 2: two point skeletons blending, colour interpolated from yellow to blue (eq. 3).
camera: {eye: [0, 0, 8], target: [0, 0, 0], up: [0, 1, 0], fov: 40}
image: {width: 640, height: 480, spp: 4}
lights: [{position: [6, 8, 10], color: [1, 1, 1]}]
background: [0.955, 0.955, 1]
model:
  blend:
    - point: {name: yellow, center: [-0.9, 0, 0], radius: 2.2, color: [0.955, 0.906, 0.349]}
    - point: {name: blue, center: [0.9, 0, 0], radius: 2.2, color: [0.349, 0.485, 0.955]}
)";

const char* const Fig6 =
    R"(# Figure 6: a 2D slice (z = 0) of point skeletons; trajectories map one of them.
camera: {eye: [0, 0, 10], target: [0, 0, 0], up: [0, 1, 0], fov: 40}
image: {width: 512, height: 512, spp: 4}
textures:
  dbg: {procedural: uv}
model:
  blend:
    - point: {name: C, center: [0, 0, 0], radius: 2.4, texture: dbg}
    - point: {name: left, center: [-1.9, 0.6, 0], radius: 1.8, color: [0.906, 0.584, 0.584]}
    - point: {name: right, center: [1.7, -0.8, 0], radius: 1.6, color: [0.584, 0.854, 0.584]}
)";

const char* const Fig8 =
    R"(# Figure 8: texture mapping an implicit coffee cup. A hierarchy of CSG, warping and blending:
# the body is a line skeleton hollowed by a second line (difference), both tapered together
# so that the cup widens towards its rim (taper warp), and a handle, a circle stretched into an
# ear (transform), is blended onto it. The star texture is on the body's line skeleton; across
# the handle's blend its (u, v) come from eq.-7 trajectories.
camera: {auto: true, fov: 30}
image: {width: 1024, height: 768, spp: 4}
sky: {zenith: [0.88, 0.9, 0.95], horizon: [0.98, 0.97, 0.95], strength: 0}
ground: {height: -0.72, texture: {name: wood, scale: [0.3, 0.3]}}
textures:
  star: {file: "builtin:star.png"}
  wood: {procedural: stripes, axis: u, count: 2, softness: 1, colors: [[0.62, 0.44, 0.28], [0.52, 0.36, 0.22]]}
lights:
  - {type: point, position: [5, 8, 6], radius: 0.8, intensity: 0.9, color: [1, 0.95, 0.88]}
  - {type: directional, direction: [0.7, -0.4, -0.3], angle: 10, intensity: 0.25, color: [0.8, 0.87, 1]}
  - {type: ambient, color: [0.32, 0.32, 0.34], ground_color: [0.22, 0.18, 0.15]}
model:
  blend:
    - taper:  # linear over the whole cup: its kinks (at from and to) are off the surface
        from: -1
        to: 3.6
        scale_from: 0.82
        scale_to: 1.1
        child:
          difference:
            - line: {name: body, from: [0, 0.7, 0], to: [0, 2.5, 0], radius: 2.0, strength: 3, texture: {name: star, mirror_u: true, scale: [1, 1.59], offset: [0.05, -0.222]}, specular: 0.6, roughness: 0.3}
            - line: {name: hollow, from: [0, 1.2, 0], to: [0, 4.2, 0], radius: 1.62, strength: 3, color: [0.94, 0.92, 0.86]}
    - transform:
        translate: [1.72, 1.55, 0]
        scale: [0.75, 1.1, 1]
        child:
          circle: {name: handle, center: [0, 0, 0], normal: [0, 0, 1], circle_radius: 0.62, radius: 0.36, strength: 3, color: [0.94, 0.92, 0.86], specular: 0.6, roughness: 0.3}
)";

const char* const Fig9 =
    R"(# Figure 9: Cabrit's Murex, both mapping methods in one model. The whorls are a controlled
# blend of a repeated sequence (15 copies of one segment group along a logarithmic spiral,
# each turned 120° about the axis and grown 1.2 times), chained so that each copy melts into
# its neighbours but meets the whorl one turn later as a union. Each copy's three tube
# segments are a mapping region textured through one auxiliary cylinder (Zonenschein et al.);
# the spikes (cones), the bumps (points) and the canal are textured by the paper's field
# method, eq. 7 across their blends with the whorls. Subtle procedural textures: growth bands
# on the whorls, noise on the spikes and bumps. The model is printed by
# scripts/make_fig9_scene.py (it computes the spiral's coordinates).
camera: {auto: true, fov: 30}
image: {width: 1024, height: 768, spp: 4}
sky: {zenith: [0.62, 0.72, 0.86], horizon: [0.96, 0.94, 0.9], strength: 0}
textures:
  shell: {procedural: stripes, axis: v, count: 6, softness: 0.7, colors: [[0.93, 0.88, 0.8], [0.76, 0.6, 0.46]]}
  horn: {procedural: noise, scale: 8, contrast: 1.6, colors: [[0.96, 0.93, 0.88], [0.5, 0.36, 0.27]]}
lights:
  - {type: point, position: [5, 8, 6], radius: 0.6, intensity: 0.85, color: [1, 0.96, 0.9]}
  - {type: directional, direction: [0.6, -0.3, -0.5], angle: 10, intensity: 0.3, color: [0.85, 0.9, 1]}
  - {type: ambient, color: [0.3, 0.3, 0.32], ground_color: [0.2, 0.18, 0.16]}
model:
  controlled:
    neighbours: chain
    children:
      - repeat:
          count: 15
          step: {rotate: {axis: [0, 1, 0], degrees: 120}, scale: 1.20303}
          child:
            blend:
              width: 0.5
              children:
                - blend:
                    name: whorl
                    mapping: zonenschein-global
                    texture: shell
                    children:
                      - line: {name: tube0, from: [0.1, -0.21, 0], to: [0.08147, -0.2233, -0.06836], radius: 0.1134}
                      - line: {name: tube1, from: [0.08147, -0.2233, -0.06836], to: [0.01964, -0.2375, -0.1114], radius: 0.1207}
                      - line: {name: tube2, from: [0.01964, -0.2375, -0.1114], to: [-0.06015, -0.2526, -0.1042], radius: 0.1283}
                - cone: {name: shoulder, from: [0.1233, -0.188, -0.01296], to: [0.2926, -0.125, -0.03075], radius_from: 0.04037, radius_to: 0.007065, texture: horn}
                - cone: {name: spike, from: [0.1253, -0.2175, -0.01317], to: [0.2602, -0.228, -0.02735], radius_from: 0.03432, radius_to: 0.007065, texture: horn}
                - cone: {name: keel, from: [0.1209, -0.2476, -0.01271], to: [0.1991, -0.2814, -0.02092], radius_from: 0.03028, radius_to: 0.007065, texture: horn}
                - point: {name: knob15u, center: [0.0859, -0.2086, -0.1488], radius: 0.0329, texture: horn}
                - point: {name: knob15d, center: [0.08636, -0.2492, -0.1496], radius: 0.0329, texture: horn}
                - point: {name: knob23u, center: [-0.006299, -0.2191, -0.1804], radius: 0.03457, texture: horn}
                - point: {name: knob23d, center: [-0.006332, -0.2618, -0.1813], radius: 0.03457, texture: horn}
      - cone: {name: canal, from: [0.56, -3.36, 0], to: [0.96, -7.04, 0], radius_from: 0.992, radius_to: 0.256, texture: horn}
)";

const char* const Showcase =
    R"(# Every skeleton and node type in one scene: a test bed for `check`, `probe` and renders.
camera: {eye: [0, 2, 14], target: [0, 0, 0], up: [0, 1, 0], fov: 45}
image: {width: 640, height: 480, spp: 2}
textures:
  grid: {procedural: checker, cells: [8, 4]}
model:
  union:
    - blend:
        - point: {name: head, center: [-3, 1, 0], radius: 1.6, color: [0.955, 0.854, 0.485]}
        - cone: {name: horn, from: [-3, 1.5, 0], to: [-3, 3.5, 0], radius_from: 1.2, radius_to: 0.5}
        - polyline: {name: worm, points: [[-4, -1, 0], [-3, 0, 0], [-2, -1, 0]], radius: 0.9}
    - ricci:
        n: 4
        children:
          - circle: {name: ring, center: [0, 0, 0], normal: [0, 1, 0], circle_radius: 1.2, radius: 0.8, texture: grid}
          - line: {name: post, from: [0, -1.5, 0], to: [0, 1.5, 0], radius: 0.8}
    - difference:
        - point: {name: body, center: [3, 0, 0], radius: 2.4, color: [0.584, 0.798, 0.955]}
        - point: {name: bite, center: [4, 0.8, 0.8], radius: 1.4}
    - transform:
        translate: [0, -3, 0]
        rotate: {axis: [0, 0, 1], degrees: 90}
        child:
          twist:
            rate: 30
            child:
              taper:
                from: -2
                to: 2
                scale_from: 1.0
                scale_to: 0.5
                child: {line: {name: bar, from: [0, -2, 0], to: [0, 2, 0], radius: 1.0, color: [0.735, 0.906, 0.665]}}
    - bend:
        rate: 15
        child: {line: {name: arch, from: [0, 3, 0], to: [0, 6, 0], radius: 0.8}}
    - controlled:
        children:
          - point: {name: a, center: [-1, -5, 0], radius: 1.4}
          - point: {name: b, center: [0, -5, 0], radius: 1.4}
          - point: {name: c, center: [1, -5, 0], radius: 1.4}
        edges: [[a, b], [b, c]]
)";

}  // namespace

const std::vector<Example>& Examples() {
    static const std::vector<Example> examples = {
        {"fig7c",
         "Figure 7(c): a textured line blended with a textured point, the paper's mapping "
         "(the default)",
         Fig7c},
        {"fig7a", "Figure 7(a): the same model, Zonenschein et al. with one global cylinder",
         Fig7a},
        {"fig7b", "Figure 7(b): the same model, Zonenschein et al. with one surface per primitive",
         Fig7b},
        {"fig2", "Figure 2: colour interpolated across the blend of two points", Fig2},
        {"fig6", "Figure 6: point skeletons in the plane z = 0, for trajectory plots", Fig6},
        {"fig8",
         "Figure 8: a coffee cup of CSG, warping and blending, a star texture on its line "
         "skeleton",
         Fig8},
        {"fig9",
         "Figure 9: a Murex seashell, auxiliary surfaces on the whorls and the field method "
         "on the spikes in one model",
         Fig9},
        {"showcase", "every skeleton and node type in one scene", Showcase},
    };
    return examples;
}

const Example* FindExample(const std::string& name) {
    for (const Example& e : Examples())
        if (e.name == name) return &e;
    return nullptr;
}

Scene LoadExample(const std::string& name) {
    const Example* e = FindExample(name);
    if (!e) throw Error("unknown example '" + name + "' (see `blobtex examples`)");
    return ParseScene(e->yaml, "<builtin:" + name + ">", ".");
}

std::optional<std::string> ExampleNameOf(const std::string& argument) {
    if (argument.empty()) return DefaultExampleName;
    if (argument.rfind("example:", 0) == 0) return argument.substr(8);
    std::error_code ec;
    if (!std::filesystem::exists(argument, ec) && FindExample(argument)) return argument;
    return std::nullopt;
}

Scene LoadSceneArgument(const std::string& argument) {
    const std::optional<std::string> example = ExampleNameOf(argument);
    return example ? LoadExample(*example) : LoadScene(argument);
}

}  // namespace blobtex
