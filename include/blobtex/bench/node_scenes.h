// The scenes of `blobtex bench nodes`, as scene-file text (the benchmark writes them to files
// and renders them with `blobtex render`, as a user would): one small scene per node type, each
// beside the same primitives in a plain blend, and scenes like the ones an artist wrote from
// the docs (a snowman, a textured ring, a cup), which are compared with the default scene.
#pragma once

#include <string>
#include <vector>

namespace blobtex {

struct NodeBenchCase {
    std::string name;   // the node type under test
    std::string node;   // the scene using it
    std::string plain;  // the same primitives in a plain blend (for a poly-line: one line per
                        // segment; for a circle: points around it)
};

struct ArtistBenchScene {
    std::string name, description, scene;
    double targetRatio;  // the most its time may be, as a multiple of the default scene's
};

// Every scene has the same camera, light and image block: 640×480, 4 spp.
std::vector<NodeBenchCase> NodeBenchCases();
std::vector<ArtistBenchScene> ArtistBenchScenes();

}  // namespace blobtex
