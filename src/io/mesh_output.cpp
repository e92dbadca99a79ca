#include "blobtex/io/mesh_output.h"

#include <stb_image_write.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "blobtex/core/error.h"
#include "blobtex/io/atomic_file.h"
#include "blobtex/io/file_extension.h"
#include "blobtex/io/image_output.h"

namespace blobtex {

namespace {

bool HasAtlas(const SurfaceMesh& mesh) { return mesh.atlas.size > 0; }

// The atlas's PNG beside `path`: "cup.gltf" → "cup_atlas.png".
std::string AtlasPath(const std::string& path) {
    std::filesystem::path p(path);
    return (p.parent_path() / (p.stem().string() + "_atlas.png")).string();
}
std::string MtlPath(const std::string& path) {
    std::filesystem::path p(path);
    return (p.parent_path() / (p.stem().string() + ".mtl")).string();
}
std::string FileName(const std::string& path) {
    return std::filesystem::path(path).filename().string();
}

std::vector<unsigned char> EncodePng(const TextureAtlas& atlas) {
    std::vector<unsigned char> texels(atlas.rgb.size());
    for (size_t i = 0; i < texels.size(); ++i) texels[i] = EncodeSrgb8(atlas.rgb[i]);
    std::vector<unsigned char> png;
    const auto append = [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<unsigned char>*>(context);
        const auto* bytes = static_cast<const unsigned char*>(data);
        out->insert(out->end(), bytes, bytes + size);
    };
    if (!stbi_write_png_to_func(append, &png, atlas.size, atlas.size, 3, texels.data(),
                                3 * atlas.size))
        throw std::runtime_error("cannot encode the atlas as PNG");
    return png;
}

void WriteBytes(const std::string& path, const void* data, size_t size) {
    WriteAtomically(path, [&](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
        out.close();
        if (!out) throw std::runtime_error("cannot write " + path);
    });
}

// ---- glTF ---------------------------------------------------------------------------------

// The vertices as glTF stores them: one per (vertex, corner uv) pair when there is an atlas
// (a vertex has a (u, v) in each face's tile), else the mesh's own.
struct GltfVertices {
    std::vector<float> positions, normals, colors, uvs;
    std::vector<uint32_t> indices;
    Vec3 lo{std::numeric_limits<double>::infinity()}, hi{-std::numeric_limits<double>::infinity()};

    void Add(const SurfaceMesh& mesh, uint32_t v) {
        const Vec3& p = mesh.positions[v];
        for (int k = 0; k < 3; ++k) {
            positions.push_back(static_cast<float>(p[k]));
            normals.push_back(static_cast<float>(mesh.normals[v][k]));
            colors.push_back(static_cast<float>(std::clamp(mesh.colors[v][k], 0.0, 1.0)));
            lo[k] = std::min(lo[k], static_cast<double>(positions.back()));
            hi[k] = std::max(hi[k], static_cast<double>(positions.back()));
        }
    }
};

GltfVertices GltfVerticesOf(const SurfaceMesh& mesh) {
    GltfVertices out;
    if (!HasAtlas(mesh)) {
        for (uint32_t v = 0; v < mesh.positions.size(); ++v) out.Add(mesh, v);
        for (const auto& t : mesh.triangles)
            out.indices.insert(out.indices.end(), t.begin(), t.end());
        return out;
    }
    struct Corner {
        uint32_t vertex;
        uint64_t uvBits;
        bool operator==(const Corner&) const = default;
    };
    struct CornerHash {
        size_t operator()(const Corner& c) const noexcept {
            return std::hash<uint64_t>()(c.uvBits * 0x9E3779B97F4A7C15ull ^ c.vertex);
        }
    };
    // A vertex's corners in one tile share their uv; in another tile it is another vertex.
    std::unordered_map<Corner, uint32_t, CornerHash> index;
    index.reserve(mesh.triangles.size() * 2);
    for (size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int c = 0; c < 3; ++c) {
            const uint32_t v = mesh.triangles[t][c];
            const std::array<float, 2>& uv = mesh.atlas.cornerUv[3 * t + c];
            uint32_t us, vs;
            std::memcpy(&us, &uv[0], 4);
            std::memcpy(&vs, &uv[1], 4);
            auto [it, added] = index.try_emplace(Corner{v, static_cast<uint64_t>(us) << 32 | vs},
                                                 static_cast<uint32_t>(out.positions.size() / 3));
            if (added) {
                out.Add(mesh, v);
                out.uvs.push_back(uv[0]);
                out.uvs.push_back(uv[1]);
            }
            out.indices.push_back(it->second);
        }
    return out;
}

// Appends `data` to the buffer as a bufferView (4-byte aligned) and returns its index.
template <class T>
int AddView(tinygltf::Model& model, const std::vector<T>& data, int target) {
    std::vector<unsigned char>& buffer = model.buffers[0].data;
    while (buffer.size() % 4) buffer.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = data.size() * sizeof(T);
    view.target = target;
    const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
    buffer.insert(buffer.end(), bytes, bytes + view.byteLength);
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size()) - 1;
}

int AddAccessor(tinygltf::Model& model, int view, int componentType, int type, size_t count) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = componentType;
    a.type = type;
    a.count = count;
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size()) - 1;
}

void WriteGltf(const std::string& path, const SurfaceMesh& mesh, bool binary) {
    const GltfVertices g = GltfVerticesOf(mesh);
    const size_t n = g.positions.size() / 3;
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "blobtex";
    model.buffers.emplace_back();
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    const auto attribute = [&](const char* name, const std::vector<float>& data, int type) {
        const int view = AddView(model, data, TINYGLTF_TARGET_ARRAY_BUFFER);
        primitive.attributes[name] =
            AddAccessor(model, view, TINYGLTF_COMPONENT_TYPE_FLOAT, type, n);
        return primitive.attributes[name];
    };
    const int position = attribute("POSITION", g.positions, TINYGLTF_TYPE_VEC3);
    model.accessors[position].minValues = {g.lo.x, g.lo.y, g.lo.z};
    model.accessors[position].maxValues = {g.hi.x, g.hi.y, g.hi.z};
    attribute("NORMAL", g.normals, TINYGLTF_TYPE_VEC3);
    attribute(HasAtlas(mesh) ? "_BLENDED_COLOR" : "COLOR_0", g.colors, TINYGLTF_TYPE_VEC3);
    if (HasAtlas(mesh)) attribute("TEXCOORD_0", g.uvs, TINYGLTF_TYPE_VEC2);
    primitive.indices =
        AddAccessor(model, AddView(model, g.indices, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, g.indices.size());

    tinygltf::Material material;
    material.name = "blobtex";
    material.pbrMetallicRoughness.baseColorFactor = {1, 1, 1, 1};
    material.pbrMetallicRoughness.metallicFactor = 0;
    material.pbrMetallicRoughness.roughnessFactor = 0.5;
    if (HasAtlas(mesh)) {
        const std::vector<unsigned char> png = EncodePng(mesh.atlas);
        tinygltf::Image image;
        image.name = "atlas";
        if (binary) {
            image.bufferView = AddView(model, png, 0);
            model.bufferViews[image.bufferView].target = 0;  // image data: no GPU target
            image.mimeType = "image/png";
        } else {
            const std::string atlasPath = AtlasPath(path);
            WriteBytes(atlasPath, png.data(), png.size());
            image.uri = FileName(atlasPath);
        }
        model.images.push_back(image);
        tinygltf::Sampler sampler;
        // Linear, no mipmaps: a mipmap would average texels of neighbouring tiles.
        sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
        sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
        sampler.wrapS = sampler.wrapT = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
        model.samplers.push_back(sampler);
        tinygltf::Texture texture;
        texture.source = 0;
        texture.sampler = 0;
        model.textures.push_back(texture);
        material.pbrMetallicRoughness.baseColorTexture.index = 0;
    }
    model.materials.push_back(material);
    primitive.material = 0;
    tinygltf::Mesh gltfMesh;
    gltfMesh.name = "surface";
    gltfMesh.primitives.push_back(primitive);
    model.meshes.push_back(gltfMesh);
    tinygltf::Node node;
    node.mesh = 0;
    node.name = "surface";
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes.push_back(0);
    model.scenes.push_back(scene);
    model.defaultScene = 0;

    tinygltf::TinyGLTF writer;
    writer.SetImageWriter(nullptr, nullptr);  // images are PNG bytes or a file already written
    std::ostringstream out;
    if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/!binary, binary))
        throw std::runtime_error("cannot encode glTF for " + path);
    const std::string bytes = out.str();
    WriteBytes(path, bytes.data(), bytes.size());
}

// ---- PLY and OBJ ----------------------------------------------------------------------------

void WritePly(const std::string& path, const SurfaceMesh& mesh) {
    std::string out;
    out += "ply\nformat binary_little_endian 1.0\ncomment blobtex: colours are sRGB-encoded\n";
    out += "element vertex " + std::to_string(mesh.positions.size()) + "\n";
    out += "property float x\nproperty float y\nproperty float z\n";
    out += "property float nx\nproperty float ny\nproperty float nz\n";
    out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    out += "element face " + std::to_string(mesh.triangles.size()) + "\n";
    out += "property list uchar uint vertex_indices\nend_header\n";
    const auto put = [&out](const auto& value) {
        const auto* bytes = reinterpret_cast<const char*>(&value);
        out.append(bytes, sizeof value);  // x86-64 and aarch64 are little-endian
    };
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        for (int k = 0; k < 3; ++k) put(static_cast<float>(mesh.positions[v][k]));
        for (int k = 0; k < 3; ++k) put(static_cast<float>(mesh.normals[v][k]));
        for (int k = 0; k < 3; ++k) put(EncodeSrgb8(static_cast<float>(mesh.colors[v][k])));
    }
    for (const auto& t : mesh.triangles) {
        put(static_cast<unsigned char>(3));
        for (uint32_t i : t) put(i);
    }
    WriteBytes(path, out.data(), out.size());
}

// Shortest round-trip text of a float.
void AppendNumber(std::string& out, float x) {
    char text[32];
    const auto r = std::to_chars(text, text + sizeof text, x);
    out.append(text, r.ptr);
}

void WriteObj(const std::string& path, const SurfaceMesh& mesh) {
    std::string out = "# blobtex mesh; vertex colours (after x y z) are sRGB-encoded\n";
    if (HasAtlas(mesh)) {
        const std::string atlasPath = AtlasPath(path), mtlPath = MtlPath(path);
        const std::vector<unsigned char> png = EncodePng(mesh.atlas);
        WriteBytes(atlasPath, png.data(), png.size());
        const std::string mtl =
            "newmtl blobtex\nKa 0 0 0\nKd 1 1 1\nKs 0 0 0\nmap_Kd " + FileName(atlasPath) + "\n";
        WriteBytes(mtlPath, mtl.data(), mtl.size());
        out += "mtllib " + FileName(mtlPath) + "\nusemtl blobtex\n";
    }
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        out += "v";
        for (int k = 0; k < 3; ++k) {
            out += ' ';
            AppendNumber(out, static_cast<float>(mesh.positions[v][k]));
        }
        for (int k = 0; k < 3; ++k) {
            out += ' ';
            AppendNumber(out, EncodeSrgb8(static_cast<float>(mesh.colors[v][k])) / 255.0f);
        }
        out += "\nvn";
        for (int k = 0; k < 3; ++k) {
            out += ' ';
            AppendNumber(out, static_cast<float>(mesh.normals[v][k]));
        }
        out += '\n';
    }
    if (HasAtlas(mesh))
        for (const auto& uv : mesh.atlas.cornerUv) {
            out += "vt ";
            AppendNumber(out, uv[0]);
            out += ' ';
            AppendNumber(out, 1.0f - uv[1]);  // OBJ's v points up the image
            out += '\n';
        }
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
        out += 'f';
        for (int c = 0; c < 3; ++c) {
            const std::string v = std::to_string(mesh.triangles[t][c] + 1);
            out += ' ' + v + '/';
            if (HasAtlas(mesh)) out += std::to_string(3 * t + c + 1);
            out += '/' + v;
        }
        out += '\n';
    }
    WriteBytes(path, out.data(), out.size());
}

}  // namespace

void CheckMeshPath(const std::string& path) {
    const std::string ext = LowercaseExtension(path);
    if (ext != ".glb" && ext != ".gltf" && ext != ".ply" && ext != ".obj")
        throw Error(FileLoc{path},
                    "unsupported mesh type '" + ext + "': expected " + std::string(MeshExtensions));
}

std::vector<std::string> MeshCompanionFiles(const std::string& path, const SurfaceMesh& mesh) {
    const std::string ext = LowercaseExtension(path);
    if (!HasAtlas(mesh)) return {};
    if (ext == ".gltf") return {AtlasPath(path)};
    if (ext == ".obj") return {AtlasPath(path), MtlPath(path)};
    return {};
}

void WriteMesh(const std::string& path, const SurfaceMesh& mesh) {
    CheckMeshPath(path);
    const std::string ext = LowercaseExtension(path);
    if (ext == ".glb" || ext == ".gltf") {
        WriteGltf(path, mesh, ext == ".glb");
    } else if (ext == ".ply") {
        WritePly(path, mesh);
    } else {
        WriteObj(path, mesh);
    }
}

}  // namespace blobtex
