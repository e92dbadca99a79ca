// The narrow band's lattice as plain data, and its polygonization by OpenVDB's volumeToMesh.
//
// OpenVDB is the one dependency that costs every command: its library has ~70 000 symbol
// relocations bound at load time (Debian links it with BIND_NOW), about 75 ms per process
// start on our machines, twice with the huge-page re-execution — a fifth of a default render.
// So only a small plugin (libblobtex_openvdb.so, built beside the executable) links it, and
// VolumeToMesh loads that plugin on first use: commands that do not mesh never load OpenVDB.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace blobtex {

// One block of 8³ lattice points (an OpenVDB leaf node), point (i, j, k) of it at index
// 64 i + 8 j + k. Inactive points hold only the sign of their side.
struct LatticeLeaf {
    static constexpr int Side = 8;
    static constexpr int Size = Side * Side * Side;
    std::array<int32_t, 3> origin{};  // lattice coordinates of point (0, 0, 0): multiples of 8
    std::array<float, Size> values{};
    std::array<bool, Size> active{};
    static constexpr int Index(int i, int j, int k) { return (i * Side + j) * Side + k; }
};

// Lattice points [lo, hi] (inclusive) wholly inside the surface: filled with -background.
struct LatticeBox {
    std::array<int32_t, 3> lo{}, hi{};
};

// Values are T - F: negative inside, OpenVDB's convention. Leaves are held in chunks so
// that the plugin can free each chunk once it is copied into its grid (the band's values
// are then never held twice in full).
struct LatticeVolume {
    float background = 1;  // the value of every point not in a leaf or an inside box
    std::vector<LatticeBox> inside;
    std::vector<std::vector<LatticeLeaf>> leafChunks;
};

// In lattice units (point (i, j, k) at (i, j, k)); counter-clockwise seen from outside.
struct LatticePolygons {
    std::vector<std::array<float, 3>> points;
    std::vector<std::array<uint32_t, 3>> triangles;
    std::vector<std::array<uint32_t, 4>> quads;
};

// The iso-surface 0 of `volume`, polygonized by OpenVDB (adaptivity 0). Consumes the
// volume's leaves. Throws Error when the plugin cannot be loaded (naming where it looked).
LatticePolygons VolumeToMesh(LatticeVolume& volume);

// The plugin's one entry point, by this name and type (checked by ABI version).
inline constexpr int LatticeVolumeAbi = 1;
using VolumeToMeshEntry = int (*)(int abi, LatticeVolume* volume, LatticePolygons* out, char* error,
                                  unsigned errorSize);
inline constexpr const char* VolumeToMeshSymbol = "blobtex_volume_to_mesh";
inline constexpr const char* VolumeToMeshPlugin = "libblobtex_openvdb.so";

}  // namespace blobtex
