// libblobtex_openvdb.so: the only code that links OpenVDB (why: blobtex/mesh/lattice_volume.h).
// Copies the lattice into a FloatGrid, leaf by leaf, and runs volumeToMesh on it.
#include <openvdb/openvdb.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <cstdio>
#include <exception>

#include "blobtex/mesh/lattice_volume.h"

namespace {

using blobtex::LatticeLeaf;
using LeafNode = openvdb::FloatTree::LeafNodeType;
static_assert(LeafNode::DIM == LatticeLeaf::Side);

openvdb::Coord CoordOf(const std::array<int32_t, 3>& c) { return openvdb::Coord(c[0], c[1], c[2]); }

void Polygonize(blobtex::LatticeVolume& volume, blobtex::LatticePolygons& out) {
    openvdb::initialize();
    openvdb::FloatGrid::Ptr grid = openvdb::FloatGrid::create(volume.background);
    openvdb::FloatTree& tree = grid->tree();
    for (const blobtex::LatticeBox& box : volume.inside)
        tree.fill(openvdb::CoordBBox(CoordOf(box.lo), CoordOf(box.hi)), -volume.background,
                  /*active=*/false);
    for (std::vector<LatticeLeaf>& chunk : volume.leafChunks) {
        for (const LatticeLeaf& in : chunk) {
            LeafNode& leaf = *tree.touchLeaf(CoordOf(in.origin));
            for (int i = 0; i < LatticeLeaf::Side; ++i)
                for (int j = 0; j < LatticeLeaf::Side; ++j)
                    for (int k = 0; k < LatticeLeaf::Side; ++k) {
                        const openvdb::Index offset =
                            LeafNode::coordToOffset(openvdb::Coord(i, j, k));
                        const int n = LatticeLeaf::Index(i, j, k);
                        if (in.active[n])
                            leaf.setValueOn(offset, in.values[n]);
                        else
                            leaf.setValueOff(offset, in.values[n]);
                    }
        }
        std::vector<LatticeLeaf>().swap(chunk);  // copied: free it before the next
    }
    std::vector<openvdb::Vec3s> points;
    std::vector<openvdb::Vec3I> triangles;
    std::vector<openvdb::Vec4I> quads;
    openvdb::tools::volumeToMesh(*grid, points, triangles, quads, /*isovalue=*/0.0,
                                 /*adaptivity=*/0.0);
    grid.reset();
    out.points.reserve(points.size());
    for (const openvdb::Vec3s& p : points) out.points.push_back({p.x(), p.y(), p.z()});
    out.quads.reserve(quads.size());
    for (const openvdb::Vec4I& q : quads) out.quads.push_back({q[0], q[1], q[2], q[3]});
    out.triangles.reserve(triangles.size());
    for (const openvdb::Vec3I& t : triangles) out.triangles.push_back({t[0], t[1], t[2]});
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int blobtex_volume_to_mesh(
    int abi, blobtex::LatticeVolume* volume, blobtex::LatticePolygons* out, char* error,
    unsigned errorSize) {
    if (abi != blobtex::LatticeVolumeAbi) {
        std::snprintf(error, errorSize, "plugin built for lattice ABI %d, called with %d",
                      blobtex::LatticeVolumeAbi, abi);
        return 1;
    }
    try {  // no exception crosses the plugin's C boundary
        Polygonize(*volume, *out);
        return 0;
    } catch (const std::exception& e) {
        std::snprintf(error, errorSize, "%s", e.what());
    } catch (...) {
        std::snprintf(error, errorSize, "unknown error in OpenVDB");
    }
    return 1;
}

// Checked at compile time against the loader's pointer type.
[[maybe_unused]] static constexpr blobtex::VolumeToMeshEntry EntryType = &blobtex_volume_to_mesh;
