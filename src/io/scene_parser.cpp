// The strict scene parser: YAML (and JSON) through yaml-cpp, which gives a line:column mark for
// every node. Every key is looked up explicitly and every map is checked for keys nobody asked
// for, so a misspelling is an error that points at it (pbrt's ReportUnused, Mitsuba's
// unreferenced properties).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <new>
#include <optional>
#include <set>
#include <sstream>

#include "blobtex/blobtree/node_type.h"
#include "blobtex/blobtree/primitive.h"
#include "blobtex/blobtree/sum_blend.h"
#include "blobtex/blobtree/transform.h"
#include "blobtex/io/bulk_skeletons.h"
#include "blobtex/io/embedded_files.h"
#include "blobtex/io/image.h"
#include "blobtex/io/scene.h"
#include "blobtex/skeleton/line.h"
#include "blobtex/skeleton/point.h"
#include "blobtex/skeleton/skeleton_type.h"

namespace blobtex {

namespace {

constexpr int MaxDepth = 64;  // model nesting
constexpr int MaxImageSide = 16384;
constexpr long long MaxImagePixels = 1LL << 26;
constexpr int MaxSpp = 4096;
constexpr size_t MaxSceneBytes = 64u << 20;
// Coordinates and radii: beyond this their squares (distances², r²/R²) overflow.
constexpr double MaxMagnitude = 1e150;
// Colour components (lights may be brighter than 1): products of a few stay far from FLT_MAX.
constexpr double MaxColor = 1e6;
// Flow collections ([ and {) nested deeper than this are refused before YAML reads them (its
// own guard says only "bad file"); the model's node depth has its own limit, MaxDepth.
constexpr int MaxFlowDepth = 256;
// The largest support radius at most this many times the smallest: at larger ratios the
// tracer's steps and tolerances, scaled to the scene, cannot resolve the small features.
constexpr double MaxRadiusRatio = 1e6;
// A `repeat` makes at most this many copies, and all repeats together read at most this many
// YAML nodes (the copies' nodes counted once per copy): a scene cannot build a model out of
// proportion to anything a tracer can use.
constexpr long long MaxRepeatCount = 10000;
constexpr size_t MaxExpandedNodes = 1'000'000;

std::string ShortNumber(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
}

// Where flow nesting in `text` first goes deeper than MaxFlowDepth (outside quotes and
// comments), as 1-based line and column, or nothing.
std::optional<std::pair<int, int>> TooDeepFlow(const std::string& text) {
    int depth = 0, line = 1, col = 0;
    char quote = 0;
    bool comment = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        ++col;
        if (c == '\n') {
            ++line;
            col = 0;
            comment = false;
            continue;
        }
        if (comment) continue;
        if (quote) {
            if (c == '\\' && quote == '"')
                ++i, ++col;  // an escape in a double-quoted string
            else if (c == quote)
                quote = 0;
            continue;
        }
        if (c == '"' || c == '\'') {
            quote = c;
        } else if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t')) {
            comment = true;
        } else if (c == '[' || c == '{') {
            if (++depth > MaxFlowDepth) return std::make_pair(line, col);
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return std::nullopt;
}

class SceneParser {
  public:
    SceneParser(std::string source, std::string baseDir)
        : source_(std::move(source)), baseDir_(std::move(baseDir)) {}

    Scene Parse(const std::string& text);

  private:
    // --- locations and errors ----------------------------------------------------------
    FileLoc Loc(const YAML::Mark& m) const {
        if (m.line < 0) return {source_, 1, 1};
        return {source_, m.line + 1, m.column + 1};
    }
    FileLoc Loc(const YAML::Node& n) const { return Loc(n.Mark()); }
    [[noreturn]] void Fail(const YAML::Node& n, const std::string& what) const {
        throw Error(Loc(n), what);
    }
    // Every YAML node takes at least a byte of text unless it is an alias, so reading more
    // nodes than the text has bytes means aliases are multiplying it: stop an alias bomb
    // before it builds millions of primitives.
    void Visit(const YAML::Node& n) {
        if (++visited_ > visitBudget_)
            Fail(n,
                 "the scene expands to more nodes than its text holds: YAML aliases nested "
                 "too deep (an alias bomb?)");
    }

    // A mapping whose keys are consumed one by one; Finish() rejects the rest.
    class Fields {
      public:
        Fields(SceneParser& p, const YAML::Node& node, std::string what)
            : p_(p), node_(node), what_(std::move(what)) {
            p_.Visit(node);
            if (!node.IsMap()) p_.Fail(node, "expected a mapping for " + what_);
            // YAML allows a key twice and keeps the first: a scene that says `radius` twice
            // means one of them by mistake.
            std::map<std::string, YAML::Mark> seen;
            for (auto it = node_.begin(); it != node_.end(); ++it) {
                if (!it->first.IsScalar()) continue;
                const auto [at, fresh] = seen.emplace(it->first.Scalar(), it->first.Mark());
                if (!fresh)
                    p_.Fail(it->first, "key '" + it->first.Scalar() + "' given twice in " + what_ +
                                           " (first at " + p_.Loc(at->second).ToString() + ")");
            }
        }
        YAML::Node Optional(const std::string& key) {
            known_.insert(key);
            for (auto it = node_.begin(); it != node_.end(); ++it)
                if (it->first.IsScalar() && it->first.Scalar() == key) return it->second;
            return YAML::Node(YAML::NodeType::Undefined);
        }
        YAML::Node Required(const std::string& key) {
            YAML::Node n = Optional(key);
            if (!n.IsDefined()) p_.Fail(node_, "missing key '" + key + "' in " + what_);
            return n;
        }
        const YAML::Node& Map() const { return node_; }
        bool Known(const std::string& key) const { return known_.count(key) > 0; }
        void Finish() const {
            for (auto it = node_.begin(); it != node_.end(); ++it) {
                if (!it->first.IsScalar()) p_.Fail(it->first, "expected a key name in " + what_);
                if (!known_.count(it->first.Scalar())) {
                    std::string expected;
                    for (const auto& k : known_) expected += (expected.empty() ? "" : ", ") + k;
                    p_.Fail(it->first, "unknown key '" + it->first.Scalar() + "' in " + what_ +
                                           "; expected one of: " + expected);
                }
            }
        }

      private:
        SceneParser& p_;
        YAML::Node node_;
        std::string what_;
        std::set<std::string> known_;
    };

    // --- scalars and vectors -----------------------------------------------------------
    double Number(const YAML::Node& n, const std::string& what) {
        Visit(n);
        if (!n.IsScalar()) Fail(n, "expected a number for " + what);
        double v;
        try {
            v = n.as<double>();
        } catch (const YAML::Exception&) {
            Fail(n, "expected a number for " + what + ", got '" + n.Scalar() + "'");
        }
        if (!std::isfinite(v))
            Fail(n, "expected a finite number for " + what + ", got '" + n.Scalar() + "'");
        if (std::abs(v) > MaxMagnitude)
            Fail(n, "expected a number of magnitude at most 1e150 for " + what + ", got '" +
                        n.Scalar() + "' (beyond it, squared distances overflow)");
        return v;
    }
    double Positive(const YAML::Node& n, const std::string& what) {
        const double v = Number(n, what);
        if (!(v > 0)) Fail(n, "expected a positive number for " + what + ", got " + n.Scalar());
        return v;
    }
    double NumberOr(Fields& f, const std::string& key, double fallback, const std::string& what) {
        const YAML::Node n = f.Optional(key);
        return n.IsDefined() ? Number(n, what) : fallback;
    }
    long long Integer(const YAML::Node& n, const std::string& what, long long lo, long long hi) {
        const double v = Number(n, what);
        if (v != std::floor(v))
            Fail(n, "expected a whole number for " + what + ", got " + n.Scalar());
        if (v < static_cast<double>(lo) || v > static_cast<double>(hi))
            Fail(n, "expected " + what + " in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                        "], got " + n.Scalar());
        return static_cast<long long>(v);
    }
    std::string String(const YAML::Node& n, const std::string& what) {
        Visit(n);
        if (!n.IsScalar()) Fail(n, "expected a string for " + what);
        return n.Scalar();
    }
    bool Bool(const YAML::Node& n, const std::string& what) {
        Visit(n);
        if (n.IsScalar()) {
            const std::string& s = n.Scalar();
            if (s == "true") return true;
            if (s == "false") return false;
        }
        Fail(n, "expected true or false for " + what);
    }
    Vec3 Vector3(const YAML::Node& n, const std::string& what) {
        Visit(n);
        if (!n.IsSequence()) Fail(n, "expected a list of 3 numbers for " + what);
        if (n.size() != 3)
            Fail(n,
                 "expected a list of 3 numbers for " + what + ", got " + std::to_string(n.size()));
        return {Number(n[0], what), Number(n[1], what), Number(n[2], what)};
    }
    // A colour as every colour picker gives it: [r, g, b] in sRGB (0..1), or "#rrggbb"; or
    // {linear: [r, g, b]} for linear RGB. Returned linear, as the renderer works.
    Vec3 Color(const YAML::Node& n, const std::string& what) {
        Visit(n);
        Vec3 c;
        if (n.IsMap()) {
            Fields f(*this, n, what);
            const YAML::Node linear = f.Optional("linear");
            f.Finish();
            if (!linear.IsDefined()) Fail(n, "missing key 'linear' in " + what);
            c = Vector3(linear, what + " 'linear'");
        } else if (n.IsScalar()) {
            c = HexColor(n, what);
        } else {
            c = Vector3(n, what);
            if (c.x < 0 || c.y < 0 || c.z < 0)
                Fail(n, "expected non-negative components for " + what);
            for (int k = 0; k < 3; ++k) c[k] = SrgbToLinear(static_cast<float>(c[k]));
        }
        if (c.x < 0 || c.y < 0 || c.z < 0) Fail(n, "expected non-negative components for " + what);
        // Pixels are floats: a colour of 1e90 times a light overflows them (found by fuzzing).
        if (std::max({c.x, c.y, c.z}) > MaxColor)
            Fail(n, "expected components of at most 1e6 (in linear RGB) for " + what);
        return c;
    }
    Vec3 HexColor(const YAML::Node& n, const std::string& what) {
        const std::string& s = n.Scalar();
        const auto hexDigit = [](char ch) { return std::isxdigit(static_cast<unsigned char>(ch)); };
        if (s.size() != 7 || s[0] != '#' || !std::all_of(s.begin() + 1, s.end(), hexDigit))
            Fail(n, "expected a colour for " + what + " as [r, g, b] (sRGB), \"#rrggbb\" or " +
                        "{linear: [r, g, b]}, got '" + s + "'");
        Vec3 c;
        for (int k = 0; k < 3; ++k)
            c[k] = SrgbToLinear(static_cast<float>(std::stoi(s.substr(1 + 2 * k, 2), nullptr, 16)) /
                                255.0f);
        return c;
    }
    Vec3 NonZero(const YAML::Node& n, const std::string& what) {
        const Vec3 v = Vector3(n, what);
        if (!(glm::length(v) > 1e-12)) Fail(n, "expected a non-zero vector for " + what);
        return v;
    }
    // A list of children: either a sequence or a mapping {children: [...]}.
    std::vector<std::unique_ptr<Node>> Children(const YAML::Node& seq, const std::string& kind,
                                                int depth) {
        Visit(seq);
        if (!seq.IsSequence()) Fail(seq, "expected a list of child nodes for '" + kind + "'");
        if (seq.size() == 0) Fail(seq, "expected at least one child in '" + kind + "'");
        std::vector<std::unique_ptr<Node>> out;
        for (const YAML::Node& c : seq) {
            if (c.IsMap() && c.size() == 1 && c.begin()->first.IsScalar() &&
                c.begin()->first.Scalar() == "repeat") {
                // In a list, a repeat stands for its copies (a controlled blend's neighbours).
                Visit(c);
                for (auto& copy : ParseRepeat(c.begin()->second, depth + 1))
                    out.push_back(std::move(copy));
            } else {
                out.push_back(ParseNode(c, depth + 1));
            }
        }
        return out;
    }

    // A primitive's (or bulk node's) explicit name: [A-Za-z0-9_.-]+, so the automatic
    // "type#n" never collides, and not used before.
    std::string UniqueName(const YAML::Node& n) {
        const std::string name = String(n, "'name'");
        if (name.empty() ||
            name.find_first_not_of(
                "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-") !=
                std::string::npos)
            Fail(n, "expected a 'name' of letters, digits, '_', '.' or '-'");
        // Inside a repeat, each copy's names end in its index (".3", nested: ".3.1").
        const std::string full = name + nameSuffix_;
        if (auto it = names_.find(full); it != names_.end())
            Fail(n, "duplicate name '" + full + "' (first used at " + it->second.ToString() + ")");
        names_[full] = Loc(n);
        return full;
    }

    // An image file named by `file` (relative to the scene), decoded whole: its resolved path
    // in `path`. The reasons say what was expected: a PNG, JPEG or OpenEXR file, whole, that
    // fits in memory.
    std::shared_ptr<const Image> LoadImage(const YAML::Node& file, const std::string& what,
                                           std::string& path) {
        const std::filesystem::path rel(String(file, what + " 'file'"));
        const std::filesystem::path resolved =
            rel.is_absolute() ? rel : std::filesystem::path(baseDir_) / rel;
        path = resolved.string();
        std::error_code ec;
        if (!std::filesystem::is_regular_file(resolved, ec))
            Fail(file, what + " file '" + path + "' does not exist or is not a file");
        std::string why;
        auto img = DecodeImageFile(path, &why);
        if (!img) Fail(file, "cannot decode " + what + " file '" + path + "': " + why);
        return std::make_shared<const Image>(std::move(*img));
    }

    // --- sections ----------------------------------------------------------------------
    void ParseCamera(const YAML::Node& n, Camera& cam);
    void ParseImage(const YAML::Node& n, ImageSettings& img);
    void ParseTextures(const YAML::Node& n, Scene& scene);
    Light ParseLight(const YAML::Node& n);
    Sky ParseSky(const YAML::Node& n);
    Ground ParseGround(const YAML::Node& n);
    std::string ParseTextureRef(const YAML::Node& n, const std::string& what,
                                TexturePlacement& placement);

    MappingMode ParseMapping(const YAML::Node& n);
    std::unique_ptr<Node> ParseNode(const YAML::Node& n, int depth);
    std::unique_ptr<Node> ParsePrimitive(const SkeletonType& type, const YAML::Node& body);
    struct Appearance;
    std::unique_ptr<Skeleton> ParseSkeleton(const SkeletonType& type, Fields& f, Appearance& look);
    struct WidenedSupport {
        double radiusScale = 1;
        double strength = 1;
    };
    WidenedSupport WidenSupport(const Appearance& look) const;
    // The keys of skeleton types that are support radii (a blend's width scales them).
    static bool IsSupportRadiusKey(const std::string& key) {
        return key == "radius" || key == "radius_from" || key == "radius_to";
    }
    void RejectOtherTypesKeys(const SkeletonType& type, const Fields& f) const;
    std::unique_ptr<Node> ParseTypedNode(const NodeType& type, const YAML::Node& body, int depth);
    TypeArgs::Value ReadKey(const TypeKey& key, const YAML::Node& n, const std::string& what);
    struct Appearance {
        double strength = 1;
        std::shared_ptr<const Kernel> kernel;
        Attributes attributes;
    };
    Appearance ParseAppearance(Fields& f);
    std::unique_ptr<Node> ParseBulk(const std::string& type, const YAML::Node& body);
    std::vector<std::unique_ptr<Node>> ParseRepeat(const YAML::Node& body, int depth);
    AuxiliarySpec ParseAuxiliarySpec(const YAML::Node& n, const std::string& what);
    // A model node's own mapping keys (`mapping`, `auxiliary`, `texture`): a region, or none.
    std::optional<MappingRegion> ParseRegion(Fields& f, const std::string& kind);
    // Gives the primitives parsed since `firstPrimitive` that no inner region took to `region`.
    void CloseRegion(MappingRegion region, const Node* node, size_t firstPrimitive);
    // Refuses a model whose largest support radius is more than MaxRadiusRatio times its
    // smallest, at the primitive with the largest.
    void CheckRadiusRatio() const {
        size_t smallest = 0, largest = 0;
        for (size_t i = 0; i < primitives_.size(); ++i) {
            const Skeleton& s = primitives_[i]->GetSkeleton();
            if (s.MinSupportRadius() < primitives_[smallest]->GetSkeleton().MinSupportRadius())
                smallest = i;
            if (s.MaxSupportRadius() > primitives_[largest]->GetSkeleton().MaxSupportRadius())
                largest = i;
        }
        if (primitives_.empty()) return;
        const double lo = primitives_[smallest]->GetSkeleton().MinSupportRadius(),
                     hi = primitives_[largest]->GetSkeleton().MaxSupportRadius();
        if (hi > MaxRadiusRatio * lo) {
            std::ostringstream what;
            what << "support radius " << hi << " is more than 1e6 times the model's smallest, "
                 << lo << " (at " << primitiveLocs_[smallest].ToString()
                 << "): no tracer resolves both scales";
            throw Error(primitiveLocs_[largest], what.str());
        }
    }

    std::string source_, baseDir_;
    double iso_ = 0.5;
    double blendWidth_ = 1;  // the nearest enclosing blend's width
    size_t visited_ = 0;
    size_t visitBudget_ = 0;
    const std::map<std::string, TextureSpec>* textures_ = nullptr;
    std::vector<const Primitive*> primitives_;
    std::vector<FileLoc> primitiveLocs_;  // where each of primitives_ was written
    std::vector<bool> inRegion_;          // whether primitives_[i] has its nearest region
    std::vector<MappingRegion> regions_;
    std::string nameSuffix_;  // inside repeats: the copies' indices
    std::map<std::string, FileLoc> names_;
    std::map<std::string, int> autoNameCount_;
};

Scene SceneParser::Parse(const std::string& text) {
    if (text.size() > MaxSceneBytes)
        throw Error(FileLoc{source_, 1, 1}, "scene file too large (over 64 MiB)");
    // Binary data: YAML text never holds NUL bytes.
    if (const size_t nul = text.find('\0'); nul != std::string::npos) {
        int line = 1, col = 1;
        for (size_t i = 0; i < nul; ++i) {
            if (text[i] == '\n') {
                ++line;
                col = 1;
            } else {
                ++col;
            }
        }
        throw Error(FileLoc{source_, line, col},
                    "binary data (a NUL byte): expected a YAML or JSON scene");
    }
    if (const auto at = TooDeepFlow(text))
        throw Error(FileLoc{source_, at->first, at->second},
                    "brackets nested deeper than " + std::to_string(MaxFlowDepth) + " levels");
    visitBudget_ = 2 * text.size() + 1024;
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw Error(Loc(e.mark), "invalid YAML: " + e.msg);
    }
    if (!root.IsMap()) {
        throw Error(root.IsDefined() && !root.IsNull() ? Loc(root) : FileLoc{source_, 1, 1},
                    "expected a mapping with a 'model' key (an empty or non-scene file?)");
    }

    Scene scene;
    scene.source = source_;
    Fields top(*this, root, "the scene");
    if (YAML::Node n = top.Optional("iso"); n.IsDefined()) scene.iso = Positive(n, "'iso'");
    iso_ = scene.iso;
    if (YAML::Node n = top.Optional("camera"); n.IsDefined()) ParseCamera(n, scene.camera);
    if (YAML::Node n = top.Optional("image"); n.IsDefined()) ParseImage(n, scene.image);
    if (YAML::Node n = top.Optional("lights"); n.IsDefined()) {
        Visit(n);
        if (!n.IsSequence()) Fail(n, "expected a list of lights for 'lights'");
        for (const YAML::Node& l : n) scene.lights.push_back(ParseLight(l));
    } else {
        scene.lights.push_back(Light{});
    }
    if (YAML::Node n = top.Optional("background"); n.IsDefined())
        scene.background = Color(n, "'background'");
    if (YAML::Node n = top.Optional("sky"); n.IsDefined()) scene.sky = ParseSky(n);
    if (YAML::Node n = top.Optional("textures"); n.IsDefined()) ParseTextures(n, scene);
    textures_ = &scene.textures;
    if (YAML::Node n = top.Optional("ground"); n.IsDefined()) scene.ground = ParseGround(n);
    if (YAML::Node n = top.Optional("auxiliary"); n.IsDefined())
        scene.auxiliary = ParseAuxiliarySpec(n, "'auxiliary'");
    if (YAML::Node n = top.Optional("mapping"); n.IsDefined()) scene.mapping = ParseMapping(n);
    const YAML::Node model = top.Optional("model");
    top.Finish();
    if (!model.IsDefined()) Fail(root, "missing key 'model': a scene needs exactly one model node");
    scene.model = ParseNode(model, 1);
    CheckRadiusRatio();
    scene.primitives = std::move(primitives_);
    scene.regions = std::move(regions_);
    return scene;
}

// One light; its `type` decides which keys it takes, so a spot's `cone_angle` on a point light
// is an unknown key that names the point light's keys.
Light SceneParser::ParseLight(const YAML::Node& n) {
    Fields f(*this, n, "a light");
    Light light;
    if (YAML::Node t = f.Optional("type"); t.IsDefined()) {
        const std::string type = String(t, "light 'type'");
        if (type == "point") {
            light.type = LightType::Point;
        } else if (type == "directional" || type == "sun") {
            light.type = LightType::Directional;
        } else if (type == "spot") {
            light.type = LightType::Spot;
        } else if (type == "area") {
            light.type = LightType::Area;
        } else if (type == "ambient") {
            light.type = LightType::Ambient;
        } else {
            Fail(t, "unknown light type '" + type +
                        "'; expected point, directional (or sun), spot, area or ambient");
        }
    }
    if (YAML::Node c = f.Optional("color"); c.IsDefined()) light.color = Color(c, "light 'color'");
    if (YAML::Node i = f.Optional("intensity"); i.IsDefined()) {
        light.intensity = Number(i, "light 'intensity'");
        if (!(light.intensity >= 0 && light.intensity <= MaxColor))
            Fail(i, "expected light 'intensity' in [0, 1e6]");
    }
    const auto degrees = [&](const YAML::Node& v, const std::string& what, double hi) {
        const double d = Number(v, what);
        if (!(d > 0 && d < hi))
            Fail(v, "expected " + what + " in (0, " + std::to_string(static_cast<int>(hi)) +
                        ") degrees");
        return d;
    };
    const LightType type = light.type;
    if (type == LightType::Point || type == LightType::Spot || type == LightType::Area)
        light.position = Vector3(f.Required("position"), "light 'position'");
    if (type == LightType::Point || type == LightType::Spot)
        if (YAML::Node r = f.Optional("radius"); r.IsDefined()) {
            light.radius = Number(r, "light 'radius'");
            if (light.radius < 0) Fail(r, "expected a light 'radius' ≥ 0");
        }
    if (type == LightType::Directional || type == LightType::Spot || type == LightType::Area)
        light.direction = NonZero(f.Required("direction"), "light 'direction'");
    if (type == LightType::Directional)
        if (YAML::Node a = f.Optional("angle"); a.IsDefined())
            light.angle = degrees(a, "light 'angle'", 90);
    if (type == LightType::Spot)
        if (YAML::Node a = f.Optional("cone_angle"); a.IsDefined())
            light.coneAngle = degrees(a, "light 'cone_angle'", 180);
    if (type == LightType::Area) {
        const YAML::Node size = f.Required("size");
        Visit(size);
        if (!size.IsSequence() || size.size() != 2)
            Fail(size, "expected light 'size' as [width, height]");
        light.width = Positive(size[0], "light 'size'");
        light.height = Positive(size[1], "light 'size'");
    }
    if (type == LightType::Ambient) {
        if (YAML::Node g = f.Optional("ground_color"); g.IsDefined())
            light.groundColor = Color(g, "light 'ground_color'");
        if (YAML::Node o = f.Optional("occlusion"); o.IsDefined())
            light.occlusion = Bool(o, "light 'occlusion'");
        if (YAML::Node d = f.Optional("occlusion_distance"); d.IsDefined())
            light.occlusionDistance = Positive(d, "light 'occlusion_distance'");
    }
    f.Finish();
    return light;
}

Sky SceneParser::ParseSky(const YAML::Node& n) {
    Fields f(*this, n, "'sky'");
    Sky sky;
    const YAML::Node zenith = f.Optional("zenith"), horizon = f.Optional("horizon"),
                     file = f.Optional("file");
    if (zenith.IsDefined()) sky.zenith = Color(zenith, "sky 'zenith'");
    if (horizon.IsDefined()) sky.horizon = Color(horizon, "sky 'horizon'");
    if (file.IsDefined()) {
        if (zenith.IsDefined() || horizon.IsDefined())
            Fail(n, "'sky' takes a 'file' or a gradient ('zenith', 'horizon'), not both");
        sky.image = LoadImage(file, "sky", sky.file);
    }
    if (YAML::Node s = f.Optional("strength"); s.IsDefined()) {
        sky.strength = Number(s, "sky 'strength'");
        if (!(sky.strength >= 0 && sky.strength <= MaxColor))
            Fail(s, "expected sky 'strength' in [0, 1e6]");
    }
    f.Finish();
    return sky;
}

Ground SceneParser::ParseGround(const YAML::Node& n) {
    Fields f(*this, n, "'ground'");
    Ground ground;
    ground.height = NumberOr(f, "height", 0, "ground 'height'");
    if (YAML::Node c = f.Optional("color"); c.IsDefined())
        ground.color = Color(c, "ground 'color'");
    if (YAML::Node t = f.Optional("texture"); t.IsDefined())
        ground.texture = ParseTextureRef(t, "ground 'texture'", ground.placement);
    ground.reflection = NumberOr(f, "reflection", 0, "ground 'reflection'");
    if (ground.reflection < 0 || ground.reflection > 1)
        Fail(f.Map(), "expected ground 'reflection' in [0, 1]");
    f.Finish();
    return ground;
}

// `texture: NAME` or `texture: {name: NAME, offset: [du, dv], scale: [su, sv], rotate: DEGREES,
// mirror_u: BOOL}`: a texture defined under `textures`, and where it sits in (u, v).
std::string SceneParser::ParseTextureRef(const YAML::Node& n, const std::string& what,
                                         TexturePlacement& placement) {
    Visit(n);
    std::string name;
    const YAML::Node nameNode = n.IsMap() ? n["name"] : n;
    if (n.IsMap()) {
        Fields f(*this, n, what);
        name = String(f.Required("name"), what + " 'name'");
        const auto pair = [&](const std::string& key, double& a, double& b) {
            const YAML::Node v = f.Optional(key);
            if (!v.IsDefined()) return;
            Visit(v);
            if (!v.IsSequence() || v.size() != 2)
                Fail(v, "expected " + what + " '" + key + "' as a pair [u, v]");
            a = Number(v[0], what + " '" + key + "'");
            b = Number(v[1], what + " '" + key + "'");
        };
        pair("offset", placement.offsetU, placement.offsetV);
        pair("scale", placement.scaleU, placement.scaleV);
        if (YAML::Node s = f.Optional("scale");
            s.IsDefined() && (placement.scaleU == 0 || placement.scaleV == 0))
            Fail(s, "expected non-zero factors for " + what + " 'scale'");
        placement.rotateDegrees = NumberOr(f, "rotate", 0, what + " 'rotate'");
        if (YAML::Node m = f.Optional("mirror_u"); m.IsDefined())
            placement.mirrorU = Bool(m, what + " 'mirror_u'");
        f.Finish();
    } else {
        name = String(n, what);
    }
    if (!textures_->count(name))
        Fail(nameNode,
             "undefined texture '" + name + "' for " + what + ": define it under 'textures'");
    return name;
}

AuxiliarySpec SceneParser::ParseAuxiliarySpec(const YAML::Node& n, const std::string& what) {
    AuxiliarySpec spec;
    Fields f(*this, n, what);
    const YAML::Node cylinder = f.Optional("cylinder"), sphere = f.Optional("sphere");
    if (cylinder.IsDefined() && sphere.IsDefined())
        Fail(n, what + " takes one of 'cylinder' or 'sphere', not both");
    if (cylinder.IsDefined()) {
        Fields c(*this, cylinder, "auxiliary 'cylinder'");
        const YAML::Node fromNode = c.Required("from");
        const Vec3 from = Vector3(fromNode, "cylinder 'from'");
        const Vec3 to = Vector3(c.Required("to"), "cylinder 'to'");
        if (!(glm::length(to - from) > 1e-9))
            Fail(fromNode, "auxiliary cylinder needs 'from' and 'to' apart");
        const double radius = Positive(c.Required("radius"), "cylinder 'radius'");
        Vec3 seam(1, 0, 0);
        if (YAML::Node s = c.Optional("seam"); s.IsDefined()) seam = NonZero(s, "cylinder 'seam'");
        c.Finish();
        spec.surface = AuxiliarySurface::Cylinder(from, to, radius, seam);
    }
    if (sphere.IsDefined()) {
        Fields c(*this, sphere, "auxiliary 'sphere'");
        const Vec3 center = Vector3(c.Required("center"), "sphere 'center'");
        const double radius = Positive(c.Required("radius"), "sphere 'radius'");
        c.Finish();
        spec.surface = AuxiliarySurface::Sphere(center, radius);
    }
    if (YAML::Node t = f.Optional("texture"); t.IsDefined()) {
        spec.texture = String(t, "auxiliary 'texture'");
        if (!textures_->count(spec.texture))
            Fail(t, "undefined texture '" + spec.texture + "' for " + what +
                        ": define it under 'textures'");
    }
    f.Finish();
    return spec;
}

MappingMode SceneParser::ParseMapping(const YAML::Node& n) {
    const std::string name = String(n, "'mapping'");
    for (MappingMode m : {MappingMode::None, MappingMode::Direct, MappingMode::Field,
                          MappingMode::ZonenscheinGlobal, MappingMode::ZonenscheinPerPrimitive})
        if (name == MappingModeName(m)) return m;
    Fail(n, "unknown mapping '" + name +
                "'; expected none, direct, field, zonenschein-global or zonenschein-per-primitive");
}

void SceneParser::ParseCamera(const YAML::Node& n, Camera& cam) {
    Fields f(*this, n, "'camera'");
    if (YAML::Node v = f.Optional("eye"); v.IsDefined()) cam.eye = Vector3(v, "camera 'eye'");
    if (YAML::Node v = f.Optional("target"); v.IsDefined())
        cam.target = Vector3(v, "camera 'target'");
    if (YAML::Node v = f.Optional("up"); v.IsDefined()) cam.up = NonZero(v, "camera 'up'");
    if (YAML::Node v = f.Optional("fov"); v.IsDefined()) {
        cam.fov = Number(v, "camera 'fov'");
        if (!(cam.fov > 0 && cam.fov < 180)) Fail(v, "expected camera 'fov' in (0, 180) degrees");
    }
    if (YAML::Node v = f.Optional("auto"); v.IsDefined()) {
        cam.autoFrame = Bool(v, "camera 'auto'");
        for (const char* key : {"eye", "target"})
            if (cam.autoFrame && n[key].IsDefined())
                Fail(n[key], std::string("camera 'auto' chooses the ") + key +
                                 ": leave it out, or set auto: false");
    }
    f.Finish();
    if (cam.autoFrame) return;  // eye and target are chosen when the image size is known
    const Vec3 view = cam.target - cam.eye;
    if (!(glm::length(view) > 1e-12)) Fail(n, "camera 'eye' and 'target' must differ");
    if (glm::length(glm::cross(glm::normalize(view), glm::normalize(cam.up))) < 1e-6)
        Fail(n, "camera 'up' must not be parallel to the viewing direction");
}

void SceneParser::ParseImage(const YAML::Node& n, ImageSettings& img) {
    Fields f(*this, n, "'image'");
    if (YAML::Node v = f.Optional("width"); v.IsDefined())
        img.width = static_cast<int>(Integer(v, "image 'width'", 1, MaxImageSide));
    if (YAML::Node v = f.Optional("height"); v.IsDefined())
        img.height = static_cast<int>(Integer(v, "image 'height'", 1, MaxImageSide));
    if (YAML::Node v = f.Optional("spp"); v.IsDefined())
        img.spp = static_cast<int>(Integer(v, "image 'spp'", 1, MaxSpp));
    f.Finish();
    if (static_cast<long long>(img.width) * img.height > MaxImagePixels)
        Fail(n, "image too large: at most " + std::to_string(MaxImagePixels) + " pixels");
}

void SceneParser::ParseTextures(const YAML::Node& n, Scene& scene) {
    Visit(n);
    if (!n.IsMap()) Fail(n, "expected a mapping of texture names for 'textures'");
    for (auto it = n.begin(); it != n.end(); ++it) {
        const std::string name = String(it->first, "a texture name");
        Fields f(*this, it->second, "texture '" + name + "'");
        TextureSpec t;
        t.name = name;
        t.loc = Loc(it->first);
        const YAML::Node file = f.Optional("file"), procedural = f.Optional("procedural");
        if (file.IsDefined() == procedural.IsDefined())
            Fail(it->second, "texture '" + name + "' needs exactly one of 'file' or 'procedural'");
        if (file.IsDefined() && String(file, "texture 'file'").rfind("builtin:", 0) == 0) {
            t.kind = TextureKind::File;
            t.file = file.Scalar();
            const std::string builtin = t.file.substr(8);
            const auto bytes = EmbeddedFile(builtin);
            if (!bytes)
                Fail(file,
                     "no built-in file '" + builtin + "' (built in: " + EmbeddedFileNames() + ")");
            std::string why;
            auto img = DecodeImageBytes(*bytes, &why);
            if (!img) Fail(file, "cannot decode built-in file '" + builtin + "': " + why);
            t.image = std::make_shared<const Image>(std::move(*img));
        } else if (file.IsDefined()) {
            t.kind = TextureKind::File;
            t.image = LoadImage(file, "texture", t.file);
        } else {
            const std::string kind = String(procedural, "texture 'procedural'");
            const auto colors = [&] {
                if (YAML::Node c = f.Optional("colors"); c.IsDefined()) {
                    Visit(c);
                    if (!c.IsSequence() || c.size() != 2)
                        Fail(c, "expected 'colors' as two colours [[r, g, b], [r, g, b]]");
                    t.colors[0] = Color(c[0], "'colors'");
                    t.colors[1] = Color(c[1], "'colors'");
                }
            };
            const auto bounded = [&](const std::string& key, double lo, double hi,
                                     double fallback) {
                const YAML::Node v = f.Optional(key);
                if (!v.IsDefined()) return fallback;
                const double x = Number(v, "texture '" + key + "'");
                if (!(x > lo && x <= hi))  // every such key is positive
                    Fail(v, "expected texture '" + key + "' in (" + ShortNumber(lo) + ", " +
                                ShortNumber(hi) + "], got " + v.Scalar());
                return x;
            };
            if (kind == "checker") {
                t.kind = TextureKind::Checker;
                if (YAML::Node c = f.Optional("cells"); c.IsDefined()) {
                    Visit(c);
                    if (!c.IsSequence() || c.size() != 2) Fail(c, "expected 'cells' as [nu, nv]");
                    t.cellsU = static_cast<int>(Integer(c[0], "'cells'", 1, 4096));
                    t.cellsV = static_cast<int>(Integer(c[1], "'cells'", 1, 4096));
                }
                colors();
            } else if (kind == "stripes") {
                t.kind = TextureKind::Stripes;
                t.count = bounded("count", 0, 4096, t.count);
                t.softness = bounded("softness", 0, 1, t.softness);
                if (YAML::Node a = f.Optional("axis"); a.IsDefined()) {
                    const std::string axis = String(a, "texture 'axis'");
                    if (axis != "u" && axis != "v")
                        Fail(a, "expected texture 'axis' to be u or v, got '" + axis + "'");
                    t.axis = axis == "u" ? 0 : 1;
                }
                colors();
            } else if (kind == "noise") {
                t.kind = TextureKind::Noise;
                t.scale = bounded("scale", 0, 4096, t.scale);
                if (YAML::Node o = f.Optional("octaves"); o.IsDefined())
                    t.octaves = static_cast<int>(Integer(o, "texture 'octaves'", 1, 12));
                t.contrast = bounded("contrast", 0, 100, t.contrast);
                if (YAML::Node sp = f.Optional("space"); sp.IsDefined()) {
                    const std::string space = String(sp, "texture 'space'");
                    if (space != "uv" && space != "object")
                        Fail(sp,
                             "expected texture 'space' to be uv or object, got '" + space + "'");
                    t.objectSpace = space == "object";
                }
                colors();
            } else if (kind == "uv") {
                t.kind = TextureKind::Uv;
            } else {
                Fail(procedural, "unknown procedural texture '" + kind +
                                     "'; expected checker, stripes, noise or uv");
            }
        }
        f.Finish();
        scene.textures[name] = std::move(t);
    }
}

std::unique_ptr<Node> SceneParser::ParseNode(const YAML::Node& n, int depth) {
    Visit(n);
    if (depth > MaxDepth)
        Fail(n, "model nested too deep: more than " + std::to_string(MaxDepth) + " levels");
    if (!n.IsMap() || n.size() != 1)
        Fail(n,
             "expected a model node: a mapping with exactly one key such as 'blend:' or 'point:'");
    // Copies: yaml-cpp's iterator yields a temporary pair.
    const YAML::Node key = n.begin()->first;
    const YAML::Node body = n.begin()->second;
    const std::string type = String(key, "a node type");
    if (const SkeletonType* skeleton = FindSkeletonType(type))
        return ParsePrimitive(*skeleton, body);
    if (type == "points" || type == "lines") return ParseBulk(type, body);
    if (type == "repeat") {  // not in a list: the blend (sum) of its copies
        auto copies = ParseRepeat(body, depth);
        if (copies.size() == 1) return std::move(copies[0]);
        return std::make_unique<SumBlend>(std::move(copies));
    }
    if (const NodeType* node = FindNodeType(type)) return ParseTypedNode(*node, body, depth);
    std::string expected;
    for (const SkeletonType* t : SkeletonTypes()) expected += t->name + ", ";
    expected += "points, lines, repeat";
    for (const NodeType* t : NodeTypes()) expected += ", " + t->name;
    Fail(key, "unknown node type '" + type + "'; expected one of: " + expected);
}

std::unique_ptr<Node> SceneParser::ParsePrimitive(const SkeletonType& type,
                                                  const YAML::Node& body) {
    Fields f(*this, body, "'" + type.name + "'");
    // The keys every primitive shares first, so that a key of another skeleton type can be told
    // apart from them before this type's missing keys are reported.
    Appearance look = ParseAppearance(f);
    RejectOtherTypesKeys(type, f);
    std::unique_ptr<Skeleton> skeleton = ParseSkeleton(type, f, look);
    // Name: explicit ones are [A-Za-z0-9_.-]+, so the automatic "type#n" never collides.
    std::string name;
    const YAML::Node nameNode = f.Optional("name");
    if (nameNode.IsDefined()) {
        name = UniqueName(nameNode);
    } else {
        name = type.name + "#" + std::to_string(++autoNameCount_[type.name]);
    }

    f.Finish();

    auto prim = std::make_unique<Primitive>(name, std::move(skeleton), std::move(look.kernel),
                                            look.strength, std::move(look.attributes));
    primitives_.push_back(prim.get());
    primitiveLocs_.push_back(Loc(body));
    return prim;
}

// `cone: {radius: 1}` means the key of a point or a line: say so, and which keys a cone takes,
// rather than that radius_to is missing.
void SceneParser::RejectOtherTypesKeys(const SkeletonType& type, const Fields& f) const {
    const auto hasKey = [](const SkeletonType& t, const std::string& key) {
        return std::any_of(t.keys.begin(), t.keys.end(),
                           [&](const TypeKey& k) { return k.name == key; });
    };
    for (auto it = f.Map().begin(); it != f.Map().end(); ++it) {
        if (!it->first.IsScalar()) continue;
        const std::string key = it->first.Scalar();
        if (key == "name" || f.Known(key) || hasKey(type, key)) continue;
        std::string owners;
        for (const SkeletonType* other : SkeletonTypes())
            if (hasKey(*other, key)) owners += (owners.empty() ? "" : ", ") + other->name;
        if (owners.empty()) continue;  // unknown everywhere: Finish says so, with the list
        std::string takes;
        for (const TypeKey& k : type.keys)
            if (k.required) takes += (takes.empty() ? "" : ", ") + k.name;
        Fail(it->first, "'" + key + "' is not a key of " + type.name + " (it is one of " + owners +
                            "); a " + type.name + " takes " + takes);
    }
}

// A registered skeleton type's keys, read by their kinds; the type builds itself from them.
std::unique_ptr<Skeleton> SceneParser::ParseSkeleton(const SkeletonType& type, Fields& f,
                                                     Appearance& look) {
    TypeArgs args;
    const WidenedSupport widen = WidenSupport(look);
    for (const TypeKey& key : type.keys) {
        const YAML::Node n = key.required ? f.Required(key.name) : f.Optional(key.name);
        if (!n.IsDefined()) continue;
        TypeArgs::Value v = ReadKey(key, n, type.name + " '" + key.name + "'");
        if (IsSupportRadiusKey(key.name)) v.number *= widen.radiusScale;
        args.Set(key.name, std::move(v));
    }
    look.strength = widen.strength;
    return type.build(args);
}

// The enclosing blend's width W about a primitive's lone surface (at x·R, where c·h(x²) = T):
// every support radius scales by λ = x + W(1 − x), so the surface's distance from the edge of
// the support scales by W, and the strength becomes c·h(x²)/h(x²/λ²), which keeps c·f = T at
// the surface. Every radius of a skeleton scales alike (a cone's x is the same at both ends).
SceneParser::WidenedSupport SceneParser::WidenSupport(const Appearance& look) const {
    if (blendWidth_ == 1) return {1, look.strength};
    const Kernel& k = *look.kernel;
    const double x = k.IsoDistance(iso_ / std::abs(look.strength), 1);
    const double lambda = x + blendWidth_ * (1 - x);
    const double strength = look.strength * k.Profile(x * x) / k.Profile(x * x / (lambda * lambda));
    return {lambda, strength};
}

// A registered node type's keys, read by their kinds (children parsed as nodes); the type
// builds itself from them. A list-form type's body may be the list of children itself.
std::unique_ptr<Node> SceneParser::ParseTypedNode(const NodeType& type, const YAML::Node& body,
                                                  int depth) {
    NodeArgs args;
    if (type.listForm && body.IsSequence()) {
        args.SetLocation("children", Loc(body));
        args.SetChildren("children", Children(body, type.name, depth));
        return type.build(args);
    }
    Fields f(*this, body, "'" + type.name + "'");
    const size_t firstPrimitive = primitives_.size();
    std::optional<MappingRegion> region = ParseRegion(f, type.name);
    // A blend's width applies to the primitives below it, so it is read before them.
    const double outerWidth = blendWidth_;
    if (type.name == "blend")
        if (const YAML::Node w = f.Optional("width"); w.IsDefined()) {
            blendWidth_ = Positive(w, "blend 'width'");
            if (blendWidth_ < 0.05 || blendWidth_ > 20)
                Fail(w, "expected blend 'width' in [0.05, 20]");
        }
    for (const TypeKey& key : type.keys) {
        if (type.name == "blend" && key.name == "width") continue;
        const YAML::Node n = key.required ? f.Required(key.name) : f.Optional(key.name);
        if (!n.IsDefined()) continue;
        if (key.kind == KeyKind::Child || key.kind == KeyKind::Children) {
            args.SetLocation(key.name, Loc(n));
            std::vector<std::unique_ptr<Node>> children;
            if (key.kind == KeyKind::Child) {
                children.push_back(ParseNode(n, depth + 1));
            } else {
                children = Children(n, type.name, depth);
            }
            args.SetChildren(key.name, std::move(children));
        } else {
            args.Set(key.name, ReadKey(key, n, type.name + " '" + key.name + "'"));
        }
    }
    f.Finish();
    blendWidth_ = outerWidth;
    std::unique_ptr<Node> node = type.build(args);
    if (region) CloseRegion(std::move(*region), node.get(), firstPrimitive);
    return node;
}

// `name`, `mapping`, `auxiliary` and `texture` on a model node (not a primitive): the subtree
// is a mapping region when it has any of the last three.
std::optional<MappingRegion> SceneParser::ParseRegion(Fields& f, const std::string& kind) {
    MappingRegion region;
    const YAML::Node nameNode = f.Optional("name"), mapping = f.Optional("mapping"),
                     auxiliary = f.Optional("auxiliary"), texture = f.Optional("texture");
    region.name = nameNode.IsDefined()
                      ? UniqueName(nameNode)
                      : kind + "#" + std::to_string(++autoNameCount_[kind]) + nameSuffix_;
    if (!mapping.IsDefined() && !auxiliary.IsDefined() && !texture.IsDefined()) return std::nullopt;
    if (mapping.IsDefined()) region.mode = ParseMapping(mapping);
    if (auxiliary.IsDefined()) {
        if (region.mode != MappingMode::ZonenscheinGlobal)
            Fail(auxiliary, "'auxiliary' on '" + kind +
                                "' needs 'mapping: zonenschein-global' beside it (the surface is "
                                "that mapping's)");
        const AuxiliarySpec spec = ParseAuxiliarySpec(auxiliary, "'" + kind + "' 'auxiliary'");
        region.surface = spec.surface;
        region.texture = spec.texture;
    }
    if (texture.IsDefined()) {
        if (!region.texture.empty())
            Fail(texture, "give the region's texture once: in 'texture' or in 'auxiliary'");
        region.texture = ParseTextureRef(texture, "'" + kind + "' 'texture'", region.placement);
    }
    return region;
}

void SceneParser::CloseRegion(MappingRegion region, const Node* node, size_t firstPrimitive) {
    region.node = node;
    inRegion_.resize(primitives_.size(), false);
    for (size_t i = firstPrimitive; i < primitives_.size(); ++i)
        if (!inRegion_[i]) {
            inRegion_[i] = true;
            region.primitives.push_back(primitives_[i]);
        }
    regions_.push_back(std::move(region));
}

// `repeat: {count, step: {translate, rotate, scale}, child}`: the child parsed `count` times,
// copy i under the transform step^i (world = step^i · local; step as `transform` composes it:
// translate · rotate · scale), explicit names suffixed with ".i".
std::vector<std::unique_ptr<Node>> SceneParser::ParseRepeat(const YAML::Node& body, int depth) {
    if (depth > MaxDepth)
        Fail(body, "model nested too deep: more than " + std::to_string(MaxDepth) + " levels");
    Fields f(*this, body, "'repeat'");
    const YAML::Node countNode = f.Required("count");
    const long long count = Integer(countNode, "repeat 'count'", 1, MaxRepeatCount);
    Affine step;
    if (YAML::Node s = f.Optional("step"); s.IsDefined()) {
        TypeArgs args;
        Fields sf(*this, s, "repeat 'step'");
        for (const TypeKey& key : TransformNode::Description().keys) {
            if (key.kind == KeyKind::Child) continue;
            if (const YAML::Node n = sf.Optional(key.name); n.IsDefined())
                args.Set(key.name, ReadKey(key, n, "repeat step '" + key.name + "'"));
        }
        sf.Finish();
        step = WorldFromLocalOf(args);
        const double det = glm::determinant(step.linear);
        if (!(std::abs(det) > 1e-12)) Fail(s, "expected an invertible repeat 'step'");
    }
    const YAML::Node child = f.Required("child");
    f.Finish();
    std::vector<std::unique_ptr<Node>> copies;
    Affine worldFromCopy;  // step^i
    const std::string outerSuffix = nameSuffix_;
    for (long long i = 0; i < count; ++i) {
        const size_t visitedBefore = visited_;
        nameSuffix_ = outerSuffix + "." + std::to_string(i);
        std::unique_ptr<Node> copy = ParseNode(child, depth + 1);
        if (i == 0) {
            // Every copy reads the child's nodes again: budget for them, up to a bound.
            const size_t perCopy = visited_ - visitedBefore;
            const size_t more = perCopy * static_cast<size_t>(count - 1);
            if (visited_ + more > MaxExpandedNodes)
                Fail(countNode, "repeat expands the model to more than " +
                                    std::to_string(MaxExpandedNodes) +
                                    " scene nodes: lower 'count' (or use a bulk data file)");
            visitBudget_ += more;
        }
        if (i > 0) copy = std::make_unique<TransformNode>(worldFromCopy, std::move(copy));
        copies.push_back(std::move(copy));
        worldFromCopy = Compose(worldFromCopy, step);
        // A shrinking or growing step must stay within the model's scale range.
        if (!IsFinite(worldFromCopy.offset) || !(SpectralNorm(worldFromCopy.linear) < 1e12) ||
            !(std::abs(glm::determinant(worldFromCopy.linear)) > 1e-36))
            Fail(countNode, "repeat 'step' to the power " + std::to_string(i + 1) +
                                " leaves the representable range: lower 'count' or the step's "
                                "scale");
    }
    nameSuffix_ = outerSuffix;
    return copies;
}

// One key's value, checked against its kind.
TypeArgs::Value SceneParser::ReadKey(const TypeKey& key, const YAML::Node& n,
                                     const std::string& what) {
    TypeArgs::Value v;
    v.loc = Loc(n);
    switch (key.kind) {
        case KeyKind::Point:
            v.vectors = {Vector3(n, what)};
            break;
        case KeyKind::Direction:
            v.vectors = {NonZero(n, what)};
            break;
        case KeyKind::Number:
            v.number = Number(n, what);
            break;
        case KeyKind::Positive:
            v.number = Positive(n, what);
            break;
        case KeyKind::Flag:
            v.flag = Bool(n, what);
            break;
        case KeyKind::Points:
            Visit(n);
            if (!n.IsSequence() || n.size() < 2)
                Fail(n, "expected " + what + " as a list of at least 2 points");
            for (const YAML::Node& e : n) {
                v.vectors.push_back(Vector3(e, "a point of " + what));
                v.elementLocs.push_back(Loc(e));
            }
            break;
        case KeyKind::Scale: {
            const Vec3 k = n.IsSequence() ? Vector3(n, what) : Vec3(Number(n, what));
            if (!(k.x > 0 && k.y > 0 && k.z > 0)) Fail(n, "expected positive factors for " + what);
            v.vectors = {k};
            break;
        }
        case KeyKind::Rotation: {
            Fields rf(*this, n, what);
            v.vectors = {NonZero(rf.Required("axis"), what + " 'axis'")};
            v.number = Number(rf.Required("degrees"), what + " 'degrees'");
            rf.Finish();
            break;
        }
        case KeyKind::Names:
            Visit(n);
            if (!n.IsSequence()) Fail(n, "expected " + what + " as a list of pairs [a, b]");
            for (const YAML::Node& pair : n) {
                Visit(pair);
                if (!pair.IsSequence() || pair.size() != 2)
                    Fail(pair, "expected a pair [a, b] in " + what);
                for (const YAML::Node& end : pair) {
                    v.names.push_back(String(end, "an end of a pair in " + what));
                    v.elementLocs.push_back(Loc(end));
                }
            }
            break;
        case KeyKind::Word:
            v.names = {String(n, what)};
            break;
        case KeyKind::Child:
        case KeyKind::Children:
            BLOBTEX_CHECK(false);  // nodes, read by ParseTypedNode
    }
    return v;
}

// The keys every primitive (and every bulk-file row) shares: strength, kernel, attributes.
SceneParser::Appearance SceneParser::ParseAppearance(Fields& f) {
    double strength = 1;
    if (YAML::Node s = f.Optional("strength"); s.IsDefined()) {
        strength = Number(s, "'strength'");
        if (strength == 0) Fail(s, "expected a non-zero 'strength'");
    }
    std::string kernelName = "soft";
    const YAML::Node kernelNode = f.Optional("kernel");
    if (kernelNode.IsDefined()) kernelName = String(kernelNode, "'kernel'");
    double blobbiness = 4;
    if (YAML::Node b = f.Optional("blobbiness"); b.IsDefined()) {
        if (kernelName != "blinn") Fail(b, "'blobbiness' applies only to kernel: blinn");
        blobbiness = Positive(b, "'blobbiness'");
    }
    std::shared_ptr<const Kernel> kernel = MakeKernel(kernelName, blobbiness);
    if (!kernel)
        Fail(kernelNode, "unknown kernel '" + kernelName + "'; expected soft, cubic or blinn");

    Appearance look;
    Attributes& attr = look.attributes;
    if (YAML::Node c = f.Optional("color"); c.IsDefined()) attr.color = Color(c, "'color'");
    const auto unit = [&](const std::string& key, double fallback) {
        const YAML::Node n = f.Optional(key);
        if (!n.IsDefined()) return fallback;
        const double v = Number(n, "'" + key + "'");
        if (v < 0 || v > 1) Fail(n, "expected '" + key + "' in [0, 1], got " + n.Scalar());
        return v;
    };
    attr.specular = unit("specular", attr.specular);
    attr.roughness = unit("roughness", attr.roughness);
    attr.metallic = unit("metallic", attr.metallic);
    attr.reflection = unit("reflection", attr.reflection);
    // Blinn–Phong's exponent, still read: the GGX roughness of the same highlight width,
    // from α² ≈ 2/(n + 2) (Walter et al. 2007).
    if (YAML::Node s = f.Optional("shininess"); s.IsDefined()) {
        if (f.Map()["roughness"].IsDefined())
            Fail(s, "give 'roughness' or 'shininess' (the older Blinn–Phong exponent), not both");
        const double n = Number(s, "'shininess'");
        if (n < 0) Fail(s, "expected 'shininess' ≥ 0");
        attr.roughness = std::pow(2 / (n + 2), 0.25);
    }
    if (YAML::Node e = f.Optional("emission"); e.IsDefined())
        attr.emission = Color(e, "'emission'");
    if (YAML::Node t = f.Optional("texture"); t.IsDefined())
        attr.texture = ParseTextureRef(t, "'texture'", attr.placement);
    if (YAML::Node m = f.Optional("modulate"); m.IsDefined()) attr.modulate = Bool(m, "'modulate'");
    if (YAML::Node b = f.Optional("bump"); b.IsDefined()) {
        attr.bump = String(b, "'bump'");
        if (!textures_->count(attr.bump))
            Fail(b, "undefined texture '" + attr.bump + "' for 'bump': define it under 'textures'");
    }
    if (YAML::Node b = f.Optional("bump_scale"); b.IsDefined())
        attr.bumpScale = Number(b, "'bump_scale'");
    if (YAML::Node s = f.Optional("seam"); s.IsDefined()) attr.mapping.seam = NonZero(s, "'seam'");
    if (YAML::Node c = f.Optional("cap_radius"); c.IsDefined()) {
        const std::string v = String(c, "'cap_radius'");
        if (v == "support") {
            attr.mapping.capRadius = CapRadius::Support;
        } else if (v != "surface") {
            Fail(c, "expected 'cap_radius' to be surface or support");
        }
    }
    look.strength = strength;
    look.kernel = std::move(kernel);
    return look;
}

// `points: {file: ..., radius: ...}` and `lines:`: a blend of one primitive per row of a data
// file (io/bulk_skeletons.h), all sharing the node's kernel, strength and attributes; a row's
// radius and colour, when the file has them, override the node's.
std::unique_ptr<Node> SceneParser::ParseBulk(const std::string& type, const YAML::Node& body) {
    Fields f(*this, body, "'" + type + "'");
    const YAML::Node fileNode = f.Required("file");
    const std::filesystem::path rel(String(fileNode, "'" + type + "' 'file'"));
    const std::filesystem::path path =
        rel.is_absolute() ? rel : std::filesystem::path(baseDir_) / rel;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        Fail(fileNode, "data file '" + path.string() + "' does not exist or is not a file");
    std::optional<double> radius;
    const YAML::Node radiusNode = f.Optional("radius");
    if (radiusNode.IsDefined()) radius = Positive(radiusNode, "'" + type + "' 'radius'");
    std::string prefix = type == "points" ? "point" : "line";
    if (YAML::Node n = f.Optional("name"); n.IsDefined()) prefix = UniqueName(n);
    Appearance look = ParseAppearance(f);
    f.Finish();
    const WidenedSupport widen = WidenSupport(look);
    look.strength = widen.strength;

    const BulkSkeletons rows =
        ReadBulkSkeletons(path.string(), type == "points" ? BulkKind::Points : BulkKind::Lines);
    if (rows.radius.empty() && !radius)
        Fail(body, "the data file '" + path.string() + "' has no radius column: give '" + type +
                       "' a 'radius'");
    std::vector<std::unique_ptr<Node>> children;
    children.reserve(rows.Count());
    const bool numbered = prefix == "point" || prefix == "line";
    for (size_t i = 0; i < rows.Count(); ++i) {
        const double R = widen.radiusScale * (rows.radius.empty() ? *radius : rows.radius[i]);
        std::unique_ptr<Skeleton> skeleton;
        if (type == "points") {
            skeleton = std::make_unique<PointSkeleton>(rows.from[i], R);
        } else {
            skeleton = std::make_unique<LineSkeleton>(rows.from[i], rows.to[i], R);
        }
        Attributes attr = look.attributes;
        if (!rows.color.empty())  // data-file colours are sRGB, as the scene's
            for (int k = 0; k < 3; ++k)
                attr.color[k] = SrgbToLinear(static_cast<float>(rows.color[i][k]));
        std::string name = numbered ? prefix + "#" + std::to_string(++autoNameCount_[prefix])
                                    : prefix + "#" + std::to_string(i + 1);
        auto prim = std::make_unique<Primitive>(std::move(name), std::move(skeleton), look.kernel,
                                                look.strength, std::move(attr));
        primitives_.push_back(prim.get());
        primitiveLocs_.push_back(Loc(body));
        children.push_back(std::move(prim));
    }
    return std::make_unique<SumBlend>(std::move(children));
}

}  // namespace

Scene ParseScene(const std::string& text, const std::string& source, const std::string& baseDir) {
    return SceneParser(source, baseDir).Parse(text);
}

std::string ReadSceneText(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw Error(FileLoc{path}, "is a directory, expected a scene file");
    // A device (/dev/zero) or a pipe would be read for ever; a huge file is no scene.
    if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
        throw Error(FileLoc{path}, "is not a regular file (a device or a pipe), expected a scene");
    if (const auto size = std::filesystem::file_size(path, ec); !ec && size > MaxSceneBytes)
        throw Error(FileLoc{path}, "is " + std::to_string(size >> 20) +
                                       " MiB; a scene is at most 64 MiB (put bulk data in a "
                                       "`points: {file: ...}` data file)");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(FileLoc{path}, "cannot open scene file");
    std::ostringstream buf;
    buf << in.rdbuf();
    return buf.str();
}

std::string SceneBaseDir(const std::string& path) {
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    return dir.empty() ? "." : dir.string();
}

Scene LoadScene(const std::string& path) {
    const std::string text = ReadSceneText(path);
    // A scene small enough to read can still expand past memory (a model built from it):
    // that is bad input too, named by its file.
    try {
        return ParseScene(text, path, SceneBaseDir(path));
    } catch (const std::bad_alloc&) {
        throw Error(FileLoc{path}, "out of memory while building the scene");
    }
}

}  // namespace blobtex
