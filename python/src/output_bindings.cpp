// What `blobtex.Scene` makes: renders as float32 (H, W, 3) linear images with their statistics,
// meshes as arrays (and files, through the command line's writers), and images written to PNG
// or OpenEXR.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>
#include <variant>

#include "bindings.h"
#include "blobtex/io/image_output.h"
#include "blobtex/io/mesh_output.h"
#include "blobtex/mesh/mesher.h"
#include "blobtex/render/renderer.h"
#include "choices.h"
#include "compiled_scene.h"

namespace blobtex::python {

namespace {

MappingMode SceneMapping(const Scene& scene, const std::optional<std::string>& mapping) {
    if (mapping) return Choose("mapping", *mapping, MappingModeNames());
    return scene.mapping.value_or(MappingMode::Field);
}

py::dict StatsDict(const StatFields& fields) {
    py::dict d;
    for (const StatField& f : fields)
        std::visit([&](const auto& v) { d[py::str(f.name)] = v; }, f.value);
    return d;
}

py::dict RenderStatsDict(const RenderResult& r) {
    py::dict d = StatsDict(FieldsOf(r.stats));
    d["aov_low"] = r.aovLow;  // a scalar AOV's range (render/renderer.h)
    d["aov_high"] = r.aovHigh;
    return d;
}

py::tuple RenderScene(const CompiledScene& s, std::optional<int> width, std::optional<int> height,
                      std::optional<int> spp, int threads, uint64_t seed,
                      const std::optional<std::string>& mapping, const std::string& aov,
                      const std::string& intersector, const std::string& filter) {
    RenderSettings settings;
    settings.width = width.value_or(s.scene.image.width);
    settings.height = height.value_or(s.scene.image.height);
    settings.spp = spp.value_or(s.scene.image.spp);
    if (settings.width < 1 || settings.width > 16384 || settings.height < 1 ||
        settings.height > 16384)
        throw py::value_error("width and height: expected whole numbers in [1, 16384]");
    if (static_cast<long long>(settings.width) * settings.height > (1LL << 26))
        throw py::value_error("width × height: at most 2^26 pixels");
    if (settings.spp < 1 || settings.spp > 4096)
        throw py::value_error("spp: expected a whole number in [1, 4096]");
    if (threads < 0) throw py::value_error("threads: expected 0 (all cores) or more");
    settings.threads = threads;
    settings.seed = seed;
    settings.timeTexturing = true;  // the statistics returned beside the image include it
    settings.mapping = SceneMapping(s.scene, mapping);
    settings.aov = Choose("aov", aov, AovNames());
    settings.intersector = Choose("intersector", intersector, IntersectorNames());
    settings.filter = Choose("filter", filter, FilterNames());
    RenderResult r;
    {
        py::gil_scoped_release free;
        r = Render(s.scene, settings);
    }
    py::array_t<float> image(
        {static_cast<py::ssize_t>(r.height), static_cast<py::ssize_t>(r.width), py::ssize_t{3}});
    std::memcpy(image.mutable_data(), r.rgb.data(), r.rgb.size() * sizeof(float));
    return py::make_tuple(image, RenderStatsDict(r));
}

// A mesh made by BuildMesh, kept whole so that it can also be written by the mesh writers.
struct MeshHandle {
    SurfaceMesh mesh;
    MeshStats stats;
};

template <class T, class Element>
py::array_t<T> Rows(const std::vector<Element>& rows, py::ssize_t width) {
    py::array_t<T> out({static_cast<py::ssize_t>(rows.size()), width});
    T* o = out.mutable_data();
    for (size_t i = 0; i < rows.size(); ++i)
        for (py::ssize_t k = 0; k < width; ++k) o[i * width + k] = static_cast<T>(rows[i][k]);
    return out;
}

MeshHandle MeshScene(const CompiledScene& s, std::optional<int> resolution,
                     std::optional<double> cell, int textureSize, bool sharp,
                     const std::optional<std::string>& mapping, int threads) {
    MeshSettings settings;
    if (cell) {
        if (!(*cell > 0)) throw py::value_error("cell: expected a number > 0");
        settings.cell = *cell;
    }
    if (resolution) {
        if (*resolution < 2) throw py::value_error("resolution: expected a whole number ≥ 2");
        settings.resolution = *resolution;
    }
    if (textureSize < AutoTextureSize || textureSize > 16384)
        throw py::value_error("texture_size: expected -1 (automatic), 0 (none) or a size");
    if (threads < 0) throw py::value_error("threads: expected 0 (all cores) or more");
    settings.textureSize = textureSize;
    settings.sharp = sharp;
    settings.threads = threads;
    settings.mapping = SceneMapping(s.scene, mapping);
    MeshResult r;
    {
        py::gil_scoped_release free;
        r = BuildMesh(s.scene, settings);
    }
    return {std::move(r.mesh), r.stats};
}

// Bad usage, as the command line reports it before any work: a file in a folder that is not there.
void CheckOutputFolder(const std::string& path) {
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    std::error_code ec;
    if (!folder.empty() && !std::filesystem::is_directory(folder, ec))
        throw Error(FileLoc{path}, "the folder '" + folder.string() + "' does not exist");
}

void WriteImageArray(const std::string& path, const py::handle& image) {
    CheckOutputFolder(path);
    const auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(image);
    if (!a || a.ndim() != 3 || a.shape(2) != 3)
        throw py::value_error("image: expected a float array of shape (H, W, 3)");
    const float* d = a.data();
    const size_t n = static_cast<size_t>(a.size());
    std::vector<float> rgb(d, d + n);
    for (float& v : rgb)
        if (!std::isfinite(v)) v = 0;  // no NaN reaches a pixel
    py::gil_scoped_release free;
    WriteImage(path, static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)), rgb);
}

}  // namespace

void BindOutputs(py::module_& m, py::class_<CompiledScene>& cls) {
    cls.def("render", &RenderScene, py::arg("width"), py::arg("height"), py::arg("spp"),
            py::arg("threads"), py::arg("seed"), py::arg("mapping"), py::arg("aov"),
            py::arg("intersector"), py::arg("filter"));
    cls.def("mesh", &MeshScene, py::arg("resolution"), py::arg("cell"), py::arg("texture_size"),
            py::arg("sharp"), py::arg("mapping"), py::arg("threads"));

    py::class_<MeshHandle>(m, "_Mesh")
        .def_property_readonly(
            "vertices", [](const MeshHandle& h) { return Rows<double>(h.mesh.positions, 3); })
        .def_property_readonly("normals",
                               [](const MeshHandle& h) { return Rows<float>(h.mesh.normals, 3); })
        .def_property_readonly("colors",
                               [](const MeshHandle& h) { return Rows<float>(h.mesh.colors, 3); })
        .def_property_readonly(
            "triangles", [](const MeshHandle& h) { return Rows<uint32_t>(h.mesh.triangles, 3); })
        .def_property_readonly(
            "atlas",
            [](const MeshHandle& h) -> py::object {
                const TextureAtlas& a = h.mesh.atlas;
                if (a.size == 0) return py::none();
                py::array_t<float> out({py::ssize_t{a.size}, py::ssize_t{a.size}, py::ssize_t{3}});
                std::memcpy(out.mutable_data(), a.rgb.data(), a.rgb.size() * sizeof(float));
                return out;
            })
        .def_property_readonly(
            "corner_uv",
            [](const MeshHandle& h) -> py::object {
                const TextureAtlas& a = h.mesh.atlas;
                if (a.size == 0) return py::none();
                py::array_t<float> out({static_cast<py::ssize_t>(h.mesh.triangles.size()),
                                        py::ssize_t{3}, py::ssize_t{2}});
                std::memcpy(out.mutable_data(), a.cornerUv.data(),
                            a.cornerUv.size() * sizeof(float) * 2);
                return out;
            })
        .def_property_readonly("stats",
                               [](const MeshHandle& h) { return StatsDict(FieldsOf(h.stats)); })
        .def(
            "save",
            [](const MeshHandle& h, const std::filesystem::path& file) {
                const std::string path = file.string();
                CheckMeshPath(path);
                CheckOutputFolder(path);
                SurfaceMesh copy = h.mesh;
                py::gil_scoped_release free;
                WriteMesh(path, std::move(copy));
            },
            py::arg("path"));

    m.def("write_image", &WriteImageArray, py::arg("path"), py::arg("image"));
}

}  // namespace blobtex::python
