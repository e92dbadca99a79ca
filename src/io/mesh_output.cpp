#include "blobtex/io/mesh_output.h"

#include <stb_image_write.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unordered_map>

#include "blobtex/core/error.h"
#include "blobtex/core/memory_guard.h"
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
    return EncodeImagePng(atlas.size, atlas.size, atlas.rgb);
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

// glTF vertices: one per (vertex, tile) pair when there is an atlas (a vertex has a (u, v) in
// each face's tile), else the mesh's own.
template <class T>
void Release(std::vector<T>& v) {
    std::vector<T>().swap(v);
}

struct GltfIndexing {
    std::vector<uint32_t> source;  // glTF vertex → mesh vertex; empty: the identity
    std::vector<float> uvs;        // two per glTF vertex, with an atlas
    std::vector<uint32_t> indices;
};

GltfIndexing IndexForGltf(const SurfaceMesh& mesh) {
    GltfIndexing out;
    out.indices.reserve(3 * mesh.triangles.size());
    if (!HasAtlas(mesh)) {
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
                                                 static_cast<uint32_t>(out.source.size()));
            if (added) {
                out.source.push_back(v);
                out.uvs.push_back(uv[0]);
                out.uvs.push_back(uv[1]);
            }
            out.indices.push_back(it->second);
        }
    return out;
}

// Appends the bytes of `data` to the buffer as a bufferView (4-byte aligned), then releases
// `data`; returns the view's index.
template <class T>
int AddView(tinygltf::Model& model, std::vector<T>& data, int target) {
    std::vector<unsigned char>& buffer = model.buffers[0].data;
    while (buffer.size() % 4) buffer.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = data.size() * sizeof(T);
    view.target = target;
    const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
    buffer.insert(buffer.end(), bytes, bytes + view.byteLength);
    std::vector<T>().swap(data);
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

void AddAtlasMaterial(tinygltf::Model& model, tinygltf::Material& material, const std::string& path,
                      const TextureAtlas& atlas, bool binary) {
    const std::vector<unsigned char> png = EncodePng(atlas);
    tinygltf::Image image;
    image.name = "atlas";
    if (binary) {
        std::vector<unsigned char> bytes = png;
        image.bufferView = AddView(model, bytes, 0);  // image data: no GPU target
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

// The mesh's arrays become the attributes' arrays (moved, or copied and released) before the
// buffer is filled with them one by one, each released as it is copied, so that the peak is
// about the buffer twice (tinygltf copies it once), not the mesh besides.
void WriteGltf(const std::string& path, SurfaceMesh mesh, bool binary) {
    GltfIndexing indexing = IndexForGltf(mesh);
    Release(mesh.triangles);
    const bool identity = indexing.source.empty();
    const size_t n = identity ? mesh.positions.size() : indexing.source.size();
    // POSITION's min and max are those of the floats written.
    std::vector<glm::vec3> positions(n);
    Vec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
    for (size_t i = 0; i < n; ++i) {
        positions[i] = glm::vec3(mesh.positions[identity ? i : indexing.source[i]]);
        lo = glm::min(lo, Vec3(positions[i]));
        hi = glm::max(hi, Vec3(positions[i]));
    }
    Release(mesh.positions);
    const auto perVertex = [&](std::vector<glm::vec3>& values) {
        if (identity) return std::move(values);
        std::vector<glm::vec3> out(n);
        for (size_t i = 0; i < n; ++i) out[i] = values[indexing.source[i]];
        Release(values);
        return out;
    };
    std::vector<glm::vec3> normals = perVertex(mesh.normals);
    std::vector<glm::vec3> colors = perVertex(mesh.colors);
    for (glm::vec3& c : colors) c = glm::clamp(c, 0.0f, 1.0f);
    const uint64_t bytes =
        n * (3 * sizeof(glm::vec3) + (HasAtlas(mesh) ? 8 : 0)) + 4 * indexing.indices.size();
    // A .glb's lengths are 32-bit (and a .gltf's base64 buffer a third larger still).
    if (bytes > 0xF0000000ull)
        throw Error(FileLoc{path}, "the mesh needs " + std::to_string(bytes >> 20) +
                                       " MB, beyond glTF's 4 GB; use .ply or a larger --cell");
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "blobtex";
    model.buffers.emplace_back();
    model.buffers[0].data.reserve(bytes + 1024);
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    const auto attribute = [&](const char* name, int type, auto& values) {
        const int view = AddView(model, values, TINYGLTF_TARGET_ARRAY_BUFFER);
        return primitive.attributes[name] =
                   AddAccessor(model, view, TINYGLTF_COMPONENT_TYPE_FLOAT, type, n);
    };
    const int position = attribute("POSITION", TINYGLTF_TYPE_VEC3, positions);
    model.accessors[position].minValues = {lo.x, lo.y, lo.z};
    model.accessors[position].maxValues = {hi.x, hi.y, hi.z};
    attribute("NORMAL", TINYGLTF_TYPE_VEC3, normals);
    attribute(HasAtlas(mesh) ? "_BLENDED_COLOR" : "COLOR_0", TINYGLTF_TYPE_VEC3, colors);
    if (HasAtlas(mesh)) attribute("TEXCOORD_0", TINYGLTF_TYPE_VEC2, indexing.uvs);
    const size_t indexCount = indexing.indices.size();
    primitive.indices =
        AddAccessor(model, AddView(model, indexing.indices, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indexCount);

    tinygltf::Material material;
    material.name = "blobtex";
    material.pbrMetallicRoughness.baseColorFactor = {1, 1, 1, 1};
    material.pbrMetallicRoughness.metallicFactor = 0;
    material.pbrMetallicRoughness.roughnessFactor = 0.5;
    if (HasAtlas(mesh)) AddAtlasMaterial(model, material, path, mesh.atlas, binary);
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

    ReleaseFreedMemory();  // the mesh's arrays, before tinygltf copies the buffer
    tinygltf::TinyGLTF writer;
    writer.SetImageWriter(nullptr, nullptr);  // images are PNG bytes or a file already written
    WriteAtomically(path, [&](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/!binary, binary))
            throw std::runtime_error("cannot encode glTF for " + path);
        out.close();
        if (!out) throw std::runtime_error("cannot write " + path);
    });
}

// ---- PLY and OBJ ----------------------------------------------------------------------------

// A file written through a buffer of its own (large meshes are streamed, not built in memory).
class StreamedFile {
  public:
    explicit StreamedFile(const std::string& path) : out_(path, std::ios::binary) {
        buffer_.reserve(Chunk + 4096);
    }
    void Append(const void* data, size_t size) {
        buffer_.append(static_cast<const char*>(data), size);
        if (buffer_.size() >= Chunk) Flush();
    }
    void Append(const std::string& text) { Append(text.data(), text.size()); }
    template <class T>
    void Put(const T& value) {  // its bytes, as x86-64 and aarch64 store them: little-endian
        Append(&value, sizeof value);
    }
    void Number(float x) {  // the shortest text that reads back as x
        char text[32];
        const auto r = std::to_chars(text, text + sizeof text, x);
        Append(text, static_cast<size_t>(r.ptr - text));
    }
    void Close(const std::string& what) {
        Flush();
        out_.close();
        if (!out_) throw std::runtime_error("cannot write " + what);
    }

  private:
    static constexpr size_t Chunk = 1 << 20;
    void Flush() {
        out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
        buffer_.clear();
    }
    std::ofstream out_;
    std::string buffer_;
};

void WritePly(const std::string& path, const SurfaceMesh& mesh) {
    WriteAtomically(path, [&](const std::string& tmp) {
        StreamedFile out(tmp);
        out.Append(
            "ply\nformat binary_little_endian 1.0\ncomment blobtex: colours are "
            "sRGB-encoded\nelement vertex " +
            std::to_string(mesh.positions.size()) +
            "\nproperty float x\nproperty float y\nproperty float z\n"
            "property float nx\nproperty float ny\nproperty float nz\n"
            "property uchar red\nproperty uchar green\nproperty uchar blue\n"
            "element face " +
            std::to_string(mesh.triangles.size()) +
            "\nproperty list uchar uint vertex_indices\nend_header\n");
        for (size_t v = 0; v < mesh.positions.size(); ++v) {
            for (int k = 0; k < 3; ++k) out.Put(static_cast<float>(mesh.positions[v][k]));
            for (int k = 0; k < 3; ++k) out.Put(mesh.normals[v][k]);
            for (int k = 0; k < 3; ++k) out.Put(EncodeSrgb8(mesh.colors[v][k]));
        }
        for (const auto& t : mesh.triangles) {
            out.Put(static_cast<unsigned char>(3));
            for (uint32_t i : t) out.Put(i);
        }
        out.Close(path);
    });
}

void WriteObj(const std::string& path, const SurfaceMesh& mesh) {
    std::string header = "# blobtex mesh; vertex colours (after x y z) are sRGB-encoded\n";
    if (HasAtlas(mesh)) {
        const std::string atlasPath = AtlasPath(path), mtlPath = MtlPath(path);
        const std::vector<unsigned char> png = EncodePng(mesh.atlas);
        WriteBytes(atlasPath, png.data(), png.size());
        const std::string mtl =
            "newmtl blobtex\nKa 0 0 0\nKd 1 1 1\nKs 0 0 0\nmap_Kd " + FileName(atlasPath) + "\n";
        WriteBytes(mtlPath, mtl.data(), mtl.size());
        header += "mtllib " + FileName(mtlPath) + "\nusemtl blobtex\n";
    }
    WriteAtomically(path, [&](const std::string& tmp) {
        StreamedFile out(tmp);
        out.Append(header);
        const auto triple = [&](const char* tag, const auto& x) {
            out.Append(tag, std::strlen(tag));
            for (int k = 0; k < 3; ++k) {
                out.Append(" ", 1);
                out.Number(static_cast<float>(x[k]));
            }
        };
        for (size_t v = 0; v < mesh.positions.size(); ++v) {
            triple("v", mesh.positions[v]);
            const glm::vec3& c = mesh.colors[v];
            triple("", glm::vec3(EncodeSrgb8(c.r), EncodeSrgb8(c.g), EncodeSrgb8(c.b)) / 255.0f);
            triple("\nvn", mesh.normals[v]);
            out.Append("\n", 1);
        }
        if (HasAtlas(mesh))
            for (const auto& uv : mesh.atlas.cornerUv) {
                out.Append("vt ", 3);
                out.Number(uv[0]);
                out.Append(" ", 1);
                out.Number(1.0f - uv[1]);  // OBJ's v points up the image
                out.Append("\n", 1);
            }
        for (size_t t = 0; t < mesh.triangles.size(); ++t) {
            std::string line = "f";
            for (int c = 0; c < 3; ++c) {
                const std::string v = std::to_string(mesh.triangles[t][c] + 1);
                line += ' ' + v + '/';
                if (HasAtlas(mesh)) line += std::to_string(3 * t + c + 1);
                line += '/' + v;
            }
            line += '\n';
            out.Append(line);
        }
        out.Close(path);
    });
}

}  // namespace

void CheckMeshPath(const std::string& path) {
    const std::string ext = LowercaseExtension(path);
    if (ext != ".glb" && ext != ".gltf" && ext != ".ply" && ext != ".obj")
        throw Error(FileLoc{path},
                    "unsupported mesh type '" + ext + "': expected " + std::string(MeshExtensions));
}

void WriteMesh(const std::string& path, SurfaceMesh mesh) {
    CheckMeshPath(path);
    const std::string ext = LowercaseExtension(path);
    if (ext == ".glb" || ext == ".gltf") {
        WriteGltf(path, std::move(mesh), ext == ".glb");
    } else if (ext == ".ply") {
        WritePly(path, mesh);
    } else {
        WriteObj(path, mesh);
    }
}

}  // namespace blobtex
