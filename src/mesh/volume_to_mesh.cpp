#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "blobtex/core/error.h"
#include "blobtex/mesh/lattice_volume.h"

namespace blobtex {

namespace {

// Where the plugin may be: beside the binary holding this code (the executable, or the
// Python module's library once installed), beside the running executable, and the build
// folder it was built in (tests, and the Python module run from the build tree).
std::vector<std::filesystem::path> PluginFolders() {
    std::vector<std::filesystem::path> folders;
    const auto addFolderOf = [&](const std::filesystem::path& file) {
        std::error_code ec;
        const std::filesystem::path folder =
            std::filesystem::weakly_canonical(file, ec).parent_path();
        if (!ec && std::find(folders.begin(), folders.end(), folder) == folders.end())
            folders.push_back(folder);
    };
    Dl_info info{};
    if (dladdr(reinterpret_cast<const void*>(&VolumeToMesh), &info) && info.dli_fname &&
        *info.dli_fname)
        addFolderOf(info.dli_fname);
    addFolderOf("/proc/self/exe");
    addFolderOf(std::filesystem::path(BLOBTEX_PLUGIN_DIR) / VolumeToMeshPlugin);
    return folders;
}

struct Plugin {
    VolumeToMeshEntry entry = nullptr;
    std::string problem;  // why it could not be loaded
};

Plugin Load() {
    Plugin plugin;
    std::string tried;
    for (const std::filesystem::path& folder : PluginFolders()) {
        const std::filesystem::path file = folder / VolumeToMeshPlugin;
        if (!std::filesystem::exists(file)) {
            tried += (tried.empty() ? "" : ", ") + folder.string();
            continue;
        }
        // Never closed: the plugin lives as long as the process.
        void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            plugin.problem = std::string("cannot load ") + file.string() + ": " + dlerror();
            return plugin;
        }
        plugin.entry = reinterpret_cast<VolumeToMeshEntry>(dlsym(handle, VolumeToMeshSymbol));
        if (!plugin.entry) plugin.problem = file.string() + " has no " + VolumeToMeshSymbol;
        return plugin;
    }
    plugin.problem = std::string("meshing needs ") + VolumeToMeshPlugin +
                     " (built with blobtex), not found in " + tried;
    return plugin;
}

}  // namespace

LatticePolygons VolumeToMesh(LatticeVolume& volume) {
    static const Plugin plugin = Load();  // thread-safe, once
    if (!plugin.entry) throw Error(plugin.problem);
    LatticePolygons out;
    char error[512] = "";
    if (plugin.entry(LatticeVolumeAbi, &volume, &out, error, sizeof error) != 0)
        throw Error(std::string("OpenVDB's volumeToMesh failed: ") + error);
    return out;
}

}  // namespace blobtex
