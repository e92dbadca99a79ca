// `blobtex mesh` through the executable: every format, the Khronos glTF-Validator on every
// glTF written, vertex colours against `blobtex probe`, byte-identical output for any thread
// count, and bad input.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "blobtex/io/examples.h"
#include "blobtex/io/scene.h"
#include "blobtex/mesh/mesher.h"
#include "testutil/testutil.h"

namespace blobtex {
namespace {

using test::ReadAll;

// Runs the Khronos validator (scripts/validate-gltf.js) and returns its report of the file.
nlohmann::json Validate(const std::string& file) {
    const std::string command =
        "node '" BLOBTEX_SOURCE_DIR "/scripts/validate-gltf.js' '" + file + "' 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    std::string out;
    char buffer[4096];
    while (pipe && fgets(buffer, sizeof buffer, pipe)) out += buffer;
    if (pipe) pclose(pipe);
    const nlohmann::json report = nlohmann::json::parse(out, nullptr, /*exceptions=*/false);
    EXPECT_FALSE(report.is_discarded()) << "the validator did not run: " << out;
    return report;
}

tinygltf::Model LoadGltf(const std::string& path) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    const bool ok = path.ends_with(".glb") ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                                           : loader.LoadASCIIFromFile(&model, &err, &warn, path);
    EXPECT_TRUE(ok) << err;
    return model;
}

// The floats of a float accessor (tightly packed, as the writer packs them).
std::vector<float> Floats(const tinygltf::Model& m, int accessor) {
    const tinygltf::Accessor& a = m.accessors[accessor];
    const tinygltf::BufferView& v = m.bufferViews[a.bufferView];
    const int n = tinygltf::GetNumComponentsInType(a.type);
    std::vector<float> out(a.count * n);
    std::memcpy(out.data(), m.buffers[v.buffer].data.data() + v.byteOffset + a.byteOffset,
                out.size() * 4);
    return out;
}

TEST(MeshCommand, EveryFormatIsWrittenAndEveryGltfIsValid) {
    const std::string dir = test::TempDir();
    for (const char* name : {"m.glb", "m.gltf", "m.ply", "m.obj", "flat.glb"}) {
        const std::string out = dir + "/" + name;
        const std::string size = std::string(name) == "flat.glb" ? "0" : "256";
        const test::CommandResult r = test::RunBlobtex(
            "mesh -o '" + out + "' --resolution 24 --texture-size " + size + " -q");
        ASSERT_EQ(r.exitCode, 0) << name << ": " << r.err;
        ASSERT_TRUE(std::filesystem::exists(out)) << name;
    }
    EXPECT_TRUE(std::filesystem::exists(dir + "/m_atlas.png"));  // beside the .gltf and .obj
    EXPECT_TRUE(std::filesystem::exists(dir + "/m.mtl"));
    EXPECT_NE(ReadAll(dir + "/m.obj").find("mtllib m.mtl"), std::string::npos);
    EXPECT_EQ(ReadAll(dir + "/m.ply").rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
    for (const char* name : {"m.glb", "m.gltf", "flat.glb"}) {
        const nlohmann::json report = Validate(dir + "/" + name);
        EXPECT_EQ(report.value("errors", -1), 0) << name << ": " << report.dump();
        EXPECT_EQ(report.value("warnings", -1), 0) << name << ": " << report.dump();
    }
    // With an atlas: TEXCOORD_0 and a base-colour texture, the vertex colours beside them
    // (not COLOR_0, which glTF would multiply in); without: COLOR_0.
    const tinygltf::Model textured = LoadGltf(dir + "/m.glb");
    const auto& attributes = textured.meshes[0].primitives[0].attributes;
    EXPECT_TRUE(attributes.count("TEXCOORD_0"));
    EXPECT_TRUE(attributes.count("_BLENDED_COLOR"));
    EXPECT_FALSE(attributes.count("COLOR_0"));
    ASSERT_EQ(textured.images.size(), 1u);
    EXPECT_EQ(textured.materials[0].pbrMetallicRoughness.baseColorTexture.index, 0);
    const tinygltf::Model flat = LoadGltf(dir + "/flat.glb");
    const auto& flatAttributes = flat.meshes[0].primitives[0].attributes;
    ASSERT_TRUE(flatAttributes.count("COLOR_0"));
    EXPECT_TRUE(flat.images.empty());
    const std::vector<float> normals = Floats(flat, flatAttributes.at("NORMAL"));
    for (size_t i = 0; i < normals.size(); i += 3)
        ASSERT_NEAR(std::hypot(normals[i], normals[i + 1], normals[i + 2]), 1.0, 1e-6);
    for (float c : Floats(flat, flatAttributes.at("COLOR_0"))) {
        ASSERT_TRUE(std::isfinite(c));
        ASSERT_GE(c, 0.0f);
        ASSERT_LE(c, 1.0f);
    }
}

// A vertex's colour is the renderer's colour there: what `blobtex probe` reports at the same
// point (probe maps each primitive and blends the looked-up colours by eq. 3 itself).
TEST(MeshCommand, VertexColoursAreTheProbesColours) {
    const Scene scene = LoadExample(DefaultExampleName);
    MeshSettings settings;
    settings.resolution = 40;
    settings.textureSize = 0;
    const MeshResult mesh = BuildMesh(scene, settings);
    std::string points;
    std::vector<size_t> picked;
    for (size_t v = 0; v < mesh.mesh.positions.size(); v += 97) {
        char line[128];
        const Vec3& p = mesh.mesh.positions[v];
        std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", p.x, p.y, p.z);
        points += line;
        picked.push_back(v);
    }
    const test::CommandResult r =
        test::RunBlobtex(std::string("probe ") + DefaultExampleName, points);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::istringstream lines(r.out);
    std::string line;
    size_t i = 0, textured = 0;
    for (; std::getline(lines, line); ++i) {
        ASSERT_LT(i, picked.size());
        const nlohmann::json j = nlohmann::json::parse(line);
        const glm::vec3& c = mesh.mesh.colors[picked[i]];
        for (int k = 0; k < 3; ++k)
            ASSERT_NEAR(c[k], j["color"][k].get<double>(), 1e-6) << "vertex " << picked[i];
        for (const auto& primitive : j["primitives"])
            textured += primitive.value("method", "") == "trajectory";
    }
    EXPECT_EQ(i, picked.size());
    EXPECT_GT(textured, 0u);  // some of them took the eq.-7 path
}

TEST(MeshCommand, TheSameBytesForAnyThreadCount) {
    const std::string dir = test::TempDir();
    for (const char* threads : {"1", "2"}) {
        const test::CommandResult r =
            test::RunBlobtex("mesh -o '" + dir + "/t" + threads +
                             ".glb' --resolution 32 --texture-size 512 -q --threads " + threads);
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    const std::string one = ReadAll(dir + "/t1.glb"), two = ReadAll(dir + "/t2.glb");
    EXPECT_GT(one.size(), 10000u);
    EXPECT_TRUE(one == two);
}

TEST(MeshCommand, StatsNameTheWork) {
    const std::string dir = test::TempDir();
    const test::CommandResult r = test::RunBlobtex("mesh -o '" + dir + "/s.ply' --stats '" + dir +
                                                   "/s.json' --resolution 32 -q");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(ReadAll(dir + "/s.json"));
    for (const char* key : {"seconds_total", "voxels_active", "vertices", "triangles",
                            "seconds_baking", "peak_resident_mb"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_GT(j["triangles"].get<int>(), j["vertices"].get<int>());
    EXPECT_GT(j["voxels_active"].get<int>(), j["vertices"].get<int>());
    EXPECT_EQ(j["vertices_unconverged"].get<int>(), 0);
}

TEST(MeshCommand, BadInputIsExitTwoAndWritesNothing) {
    const std::string dir = test::TempDir();
    const std::string none = test::WriteFile(
        dir, "none.yaml", "iso: 1.5\nmodel: {point: {center: [0, 0, 0], radius: 1}}\n");
    const std::string out = dir + "/out";  // the outputs' folder, empty at the end
    std::filesystem::create_directory(out);
    const struct {
        std::string args, message;
    } cases[] = {
        {"mesh -o '" + out + "/x.stl'", "expected .glb, .gltf, .ply or .obj"},
        {"mesh '" + none + "' -o '" + out + "/x.glb'", "no surface"},
        {"mesh -o '" + out + "/x.glb' --cell 0", "--cell"},
        {"mesh -o '" + out + "/x.glb' --cell -0.5", "--cell"},
        {"mesh -o '" + out + "/x.glb' --cell 1e-5", "at most 8192"},
        {"mesh -o '" + out + "/x.glb' --resolution 9000", "--resolution"},
        {"mesh -o '" + out + "/x.glb' --resolution 64 --cell 0.1", "excludes"},
        {"mesh -o '" + out + "/x.glb' --texture-size -1", "--texture-size"},
    };
    for (const auto& c : cases) {
        const test::CommandResult r = test::RunBlobtex(c.args);
        EXPECT_EQ(r.exitCode, 2) << c.args << ": " << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    }
    for (const auto& entry : std::filesystem::directory_iterator(out))
        ADD_FAILURE() << "written: " << entry.path();
}

}  // namespace
}  // namespace blobtex
