// Bad input never crashes or hangs: each malformed scene gives exit 2 and one line
// `blobtex: FILE:LINE:COL: what was expected` on stderr, well under a second.
#include <gtest/gtest.h>

#include <random>

#include "testutil/testutil.h"

namespace blobtex {
namespace {

struct BadScene {
    std::string label;
    std::string text;
    std::string at;       // the error is expected where this text first (or nth) occurs
    int occurrence = 1;   // which occurrence of `at`; 0 with `at` empty means 1:1
    std::string message;  // a substring the message must contain
};

void PrintTo(const BadScene& s, std::ostream* os) { *os << s.label; }

const std::string Ball = "{point: {center: [0, 0, 0], radius: 1}}";

std::string Nested(int depth) {
    std::string s = "model: ";
    for (int i = 0; i < depth; ++i) s += "{blend: [";
    s += Ball;
    for (int i = 0; i < depth; ++i) s += "]}";
    return s + "\n";
}

std::string AliasBomb() {
    std::string s = "model:\n  blend:\n    - &p0 " + Ball + "\n";
    for (int i = 1; i <= 9; ++i) {
        s += "    - &p" + std::to_string(i) + " {blend: [";
        for (int k = 0; k < 10; ++k) s += (k ? ", *p" : "*p") + std::to_string(i - 1);
        s += "]}\n";
    }
    return s;
}

std::string Garbage() {
    std::mt19937 rng(99);
    std::string s;
    for (int i = 0; i < 4096; ++i) s += static_cast<char>(0x80 + rng() % 0x7f);  // no NUL
    return s;
}

std::vector<BadScene> Cases() {
    const std::string m = "model:\n  ";
    return {
        {"empty_file", "", "", 0, "expected a mapping with a 'model' key"},
        {"only_comments", "# nothing here\n", "", 0, "expected a mapping with a 'model' key"},
        {"no_model", "iso: 0.5\n", "iso", 1, "missing key 'model'"},
        {"list_not_map", "- 1\n- 2\n", "- 1", 1, "expected a mapping"},
        {"invalid_yaml", "model: {point: [}\n", "}", 1, "invalid YAML"},
        {"binary_nul", std::string("model:\x01\x02\0garbage", 16), std::string(1, '\0'), 1,
         "binary data"},
        {"binary_garbage", Garbage(), "", 0, "expected a mapping"},
        {"unknown_top_key", "model: " + Ball + "\nfoo: 1\n", "foo", 1, "unknown key 'foo'"},
        {"unknown_primitive_key", m + "point: {center: [0, 0, 0], radius: 1, radios: 2}\n",
         "radios", 1, "unknown key 'radios'"},
        // A misspelt key in every block of the format, each named where it stands.
        {"unknown_camera_key", "camera: {eye: [0, 0, 9], fovv: 40}\nmodel: " + Ball + "\n", "fovv",
         1, "unknown key 'fovv' in 'camera'"},
        {"unknown_image_key", "image: {width: 64, heigth: 48}\nmodel: " + Ball + "\n", "heigth", 1,
         "unknown key 'heigth' in 'image'"},
        {"unknown_light_key",
         "lights: [{position: [1, 2, 3], colour: [1, 1, 1]}]\nmodel: " + Ball + "\n", "colour", 1,
         "unknown key 'colour' in a light"},
        {"unknown_texture_key",
         "textures: {t: {procedural: checker, cels: [4, 4]}}\nmodel: " + Ball + "\n", "cels", 1,
         "unknown key 'cels' in texture 't'"},
        {"unknown_auxiliary_key",
         "auxiliary: {sphere: {center: [0, 0, 0], radius: 2}, textur: t}\nmodel: " + Ball + "\n",
         "textur", 1, "unknown key 'textur' in 'auxiliary'"},
        {"unknown_cylinder_key",
         "auxiliary: {cylinder: {from: [0, 0, 0], to: [0, 1, 0], radius: 2, sea: [1, 0, 0]}}\n"
         "model: " +
             Ball + "\n",
         "sea", 1, "unknown key 'sea' in auxiliary 'cylinder'"},
        {"unknown_sphere_key",
         "auxiliary: {sphere: {centre: [0, 0, 0], center: [0, 0, 0], radius: 2}}\nmodel: " + Ball +
             "\n",
         "centre", 1, "unknown key 'centre' in auxiliary 'sphere'"},
        {"unknown_warp_key", m + "twist: {rate: 10, rat: 2, child: " + Ball + "}\n", "rat:", 1,
         "unknown key 'rat' in 'twist'"},
        {"unknown_node_type", m + "pont: {center: [0, 0, 0], radius: 1}\n", "pont", 1,
         "unknown node type 'pont'"},
        // Numbers the tracer cannot compute with, refused at load (no hang later).
        {"radius_overflows", m + "point: {center: [0, 0, 0], radius: 1e300}\n", "1e300", 1,
         "magnitude at most 1e150"},
        {"coordinate_overflows", m + "point: {center: [0, -2e200, 0], radius: 1}\n", "-2e200", 1,
         "magnitude at most 1e150"},
        // Found by fuzzing: a colour this bright made pixels infinite.
        {"color_overflows", m + "point: {center: [0, 0, 0], radius: 1, color: [0.9, 7e93, 0.1]}\n",
         "[0.9, 7e93", 1, "at most 1e6"},
        {"color_bad_hex", m + "point: {center: [0, 0, 0], radius: 1, color: \"#12345\"}\n",
         "\"#12345", 1, "expected a colour for 'color' as [r, g, b] (sRGB), \"#rrggbb\""},
        {"color_linear_unknown_key",
         m + "point: {center: [0, 0, 0], radius: 1, color: {lin: [1, 0, 0]}}\n", "lin", 1,
         "unknown key 'lin'"},
        {"color_linear_negative",
         m + "point: {center: [0, 0, 0], radius: 1, color: {linear: [1, -1, 0]}}\n", "{linear", 1,
         "non-negative"},
        {"key_of_another_skeleton", m + "cone: {from: [0, 0, 0], to: [0, 1, 0], radius: 1}\n",
         "radius", 1,
         "'radius' is not a key of cone (it is one of point, line, circle, polyline); a cone "
         "takes from, to, radius_from, radius_to"},
        {"light_bad_type", "lights: [{type: laser, position: [0, 1, 0]}]\nmodel: " + Ball + "\n",
         "laser", 1, "unknown light type 'laser'; expected point, directional (or sun), spot"},
        {"light_key_of_another_type",
         "lights: [{position: [0, 1, 0], cone_angle: 20}]\nmodel: " + Ball + "\n", "cone_angle", 1,
         "unknown key 'cone_angle' in a light"},
        {"spot_without_direction",
         "lights: [{type: spot, position: [0, 1, 0]}]\nmodel: " + Ball + "\n", "{type: spot", 1,
         "missing key 'direction' in a light"},
        {"sun_angle_too_wide",
         "lights: [{type: sun, direction: [0, -1, 0], angle: 120}]\nmodel: " + Ball + "\n", "120",
         1, "expected light 'angle' in (0, 90) degrees"},
        {"area_size_not_pair",
         "lights: [{type: area, position: [0, 3, 0], direction: [0, -1, 0], size: 2}]\nmodel: " +
             Ball + "\n",
         "2}", 1, "expected light 'size' as [width, height]"},
        {"ground_unknown_texture", "ground: {texture: tiles}\nmodel: " + Ball + "\n", "tiles", 1,
         "undefined texture 'tiles' for ground 'texture'"},
        {"sky_unknown_key", "sky: {zenit: [0, 0, 1]}\nmodel: " + Ball + "\n", "zenit", 1,
         "unknown key 'zenit' in 'sky'"},
        {"texture_ref_zero_scale",
         "textures: {t: {procedural: uv}}\nmodel: {point: {center: [0, 0, 0], radius: 1, texture: "
         "{name: t, scale: [0, 1]}}}\n",
         "[0, 1]", 1, "expected non-zero factors for 'texture' 'scale'"},
        {"camera_auto_with_eye", "camera: {auto: true, eye: [0, 0, 5]}\nmodel: " + Ball + "\n",
         "[0, 0, 5]", 1, "camera 'auto' chooses the eye: leave it out"},
        {"roughness_out_of_range", m + "point: {center: [0, 0, 0], radius: 1, roughness: 1.5}\n",
         "1.5", 1, "expected 'roughness' in [0, 1], got 1.5"},
        {"shininess_and_roughness",
         m + "point: {center: [0, 0, 0], radius: 1, roughness: 0.2, shininess: 40}\n", "40", 1,
         "give 'roughness' or 'shininess'"},
        {"sky_file_and_gradient", "sky: {file: env.exr, zenith: [0, 0, 1]}\nmodel: " + Ball + "\n",
         "{file", 1, "'sky' takes a 'file' or a gradient"},
        {"sky_file_missing", "sky: {file: nowhere.exr}\nmodel: " + Ball + "\n", "nowhere", 1,
         "does not exist"},
        {"radius_ratio",
         m + "blend: [{point: {center: [0, 0, 0], radius: 1}}, {point: {center: [0, 0, 0], "
             "radius: 1e7}}]\n",
         "{center: [0, 0, 0], radius: 1e7", 1, "more than 1e6 times the model's smallest"},
        {"flow_too_deep", "model: " + std::string(300, '[') + "\n", "[", 257,
         "brackets nested deeper than 256 levels"},
        {"duplicate_key", m + "point: {center: [0, 0, 0], radius: 1, radius: 2}\n", "radius", 2,
         "key 'radius' given twice in 'point' (first at "},
        {"duplicate_top_key", "iso: 0.5\nmodel: " + Ball + "\niso: 0.4\n", "iso", 2,
         "key 'iso' given twice"},
        // A key with an escape and a newline in it is echoed escaped: the message stays one
        // printable line.
        {"control_characters", m + "point: {center: [0, 0, 0], radius: 1, \"a\\x1bb\\n\": 2}\n",
         "\"a", 1, "unknown key 'a\\x1bb\\x0a'"},
        {"two_node_keys", "model: {point: {center: [0, 0, 0], radius: 1}, line: {}}\n", "{point", 1,
         "exactly one key"},
        {"radius_not_number", m + "point: {center: [0, 0, 0], radius: big}\n", "big", 1,
         "expected a number"},
        {"vector_too_short", m + "point: {center: [0, 0], radius: 1}\n", "[0, 0]", 1, "3 numbers"},
        {"vector_is_scalar", m + "point: {center: 7, radius: 1}\n", "7", 1, "3 numbers"},
        {"nan_radius", m + "point: {center: [0, 0, 0], radius: .nan}\n", ".nan", 1, "finite"},
        {"infinite_coordinate", m + "point: {center: [0, .inf, 0], radius: 1}\n", ".inf", 1,
         "finite"},
        {"negative_radius", m + "point: {center: [0, 0, 0], radius: -1}\n", "-1", 1, "positive"},
        {"zero_radius", m + "line: {from: [0, 0, 0], to: [0, 1, 0], radius: 0}\n", "0}", 1,
         "positive"},
        {"missing_radius", m + "point: {center: [0, 0, 0]}\n", "{center", 1,
         "missing key 'radius'"},
        {"zero_length_line", m + "line: {from: [1, 1, 1], to: [1.0, 1, 1], radius: 1}\n",
         "[1.0, 1, 1]", 1, "must differ"},
        {"zero_normal",
         m + "circle: {center: [0, 0, 0], normal: [0, 0, 0], circle_radius: 1, radius: 0.5}\n",
         "[0, 0, 0]", 2, "non-zero"},
        {"polyline_one_point", m + "polyline: {points: [[0, 0, 0]], radius: 1}\n", "[[0", 1,
         "at least 2 points"},
        {"cone_bad_radius",
         m + "cone: {from: [0, 0, 0], to: [0, 1, 0], radius_from: 1, radius_to: -0.5}\n", "-0.5", 1,
         "positive"},
        {"empty_blend", m + "blend: []\n", "[]", 1, "at least one child"},
        {"difference_one_child", m + "difference: [" + Ball + "]\n", "[{", 1,
         "exactly two children"},
        {"undefined_texture", m + "point: {center: [0, 0, 0], radius: 1, texture: nope}\n", "nope",
         1, "undefined texture 'nope'"},
        {"undefined_bump", m + "point: {center: [0, 0, 0], radius: 1, bump: bumpy}\n", "bumpy", 1,
         "undefined texture 'bumpy'"},
        {"missing_texture_file", "textures: {t: {file: missing.png}}\nmodel: " + Ball + "\n",
         "missing.png", 1, "does not exist"},
        {"undecodable_texture_file", "textures: {t: {file: garbage.png}}\nmodel: " + Ball + "\n",
         "garbage.png", 1, "garbage.png': not a PNG, JPEG or OpenEXR file"},
        {"absurd_width", "image: {width: 100000, height: 10}\nmodel: " + Ball + "\n", "100000", 1,
         "image 'width'"},
        {"absurd_pixels", "image: {width: 16384, height: 16384}\nmodel: " + Ball + "\n", "{width",
         1, "image too large"},
        {"zero_spp", "image: {spp: 0}\nmodel: " + Ball + "\n", "0}", 1, "image 'spp'"},
        {"fractional_width", "image: {width: 64.5}\nmodel: " + Ball + "\n", "64.5", 1,
         "whole number"},
        {"fov_out_of_range", "camera: {fov: 200}\nmodel: " + Ball + "\n", "200", 1, "fov"},
        {"eye_is_target", "camera: {eye: [1, 2, 3], target: [1, 2, 3]}\nmodel: " + Ball + "\n",
         "{eye", 1, "must differ"},
        {"negative_color", m + "point: {center: [0, 0, 0], radius: 1, color: [1, -0.5, 0]}\n",
         "[1, -0.5", 1, "non-negative"},
        {"bad_kernel", m + "point: {center: [0, 0, 0], radius: 1, kernel: gauss}\n", "gauss", 1,
         "unknown kernel"},
        {"zero_strength", m + "point: {center: [0, 0, 0], radius: 1, strength: 0.0}\n", "0.0", 1,
         "non-zero 'strength'"},
        {"bool_not_bool", m + "point: {center: [0, 0, 0], radius: 1, modulate: 3}\n", "3}", 1,
         "true or false"},
        {"duplicate_name",
         m + "blend: [{point: {name: dup, center: [0, 0, 0], radius: 1}}, {point: {name: dup, "
             "center: [1, 0, 0], radius: 1}}]\n",
         "dup", 2, "duplicate name"},
        {"ricci_small_n", m + "ricci: {n: 0.5, children: [" + Ball + "]}\n", "0.5", 1, "'n'"},
        {"controlled_bad_edge",
         m + "controlled: {children: [{point: {name: a, center: [0, 0, 0], radius: 1}}], edges: "
             "[[a, zz]]}\n",
         "zz", 1, "'edges'"},
        {"controlled_edge_index_too_big",
         m + "controlled: {children: [" + Ball + ", " + Ball + "], edges: [[0, 2]]}\n", "2]]", 1,
         "child index in [0, 1]"},
        {"controlled_edge_not_a_pair",
         m + "controlled: {children: [" + Ball + ", " + Ball + "], edges: [[0, 1, 1]]}\n",
         "[0, 1, 1]", 1, "pair [a, b]"},
        {"controlled_self_edge",
         m + "controlled: {children: [" + Ball + ", " + Ball + "], edges: [[1, 1]]}\n", "1, 1]", 1,
         "two different children"},
        {"rotate_without_degrees",
         m + "transform: {rotate: {axis: [0, 1, 0]}, child: " + Ball + "}\n", "{axis", 1,
         "missing key 'degrees'"},
        {"scale_not_positive", m + "transform: {scale: [1, 0, 1], child: " + Ball + "}\n",
         "[1, 0, 1]", 1, "positive factors"},
        {"transform_without_child", m + "transform: {translate: [1, 0, 0]}\n", "{translate", 1,
         "missing key 'child'"},
        {"bend_zero_rate", m + "bend: {rate: 0, child: " + Ball + "}\n", "0,", 1,
         "non-zero bend 'rate'"},
        {"taper_reversed",
         m + "taper: {from: 1, to: -1, scale_from: 1, scale_to: 1, child: " + Ball + "}\n", "-1", 1,
         "'to' > 'from'"},
        {"light_without_position", "lights: [{color: [1, 1, 1]}]\nmodel: " + Ball + "\n", "{color",
         1, "missing key 'position'"},
        {"nesting_too_deep", Nested(80), "{blend", 65, "nested too deep"},
        {"alias_bomb", AliasBomb(), "", -1, "alias bomb"},
        {"json_trailing_garbage", "{\"model\": " + Ball + "} }\n", "}", 4, "invalid YAML"},
        {"auxiliary_both_shapes",
         "auxiliary: {cylinder: {from: [0, 0, 0], to: [0, 1, 0], radius: 1}, sphere: {center: "
         "[0, 0, 0], radius: 1}}\nmodel: " +
             Ball + "\n",
         "{cylinder", 1, "not both"},
        {"auxiliary_degenerate_cylinder",
         "auxiliary: {cylinder: {from: [0, 1, 0], to: [0, 1, 0], radius: 1}}\nmodel: " + Ball +
             "\n",
         "[0, 1, 0], to", 1, "apart"},
        {"auxiliary_undefined_texture",
         "auxiliary: {sphere: {center: [0, 0, 0], radius: 2}, texture: nope}\nmodel: " + Ball +
             "\n",
         "nope", 1, "undefined texture 'nope'"},
        {"auxiliary_zero_radius",
         "auxiliary: {sphere: {center: [0, 0, 0], radius: 0}}\nmodel: " + Ball + "\n", "0}}", 1,
         "positive"},
        {"unknown_mapping", "mapping: zonenschein\nmodel: " + Ball + "\n", "zonenschein", 1,
         "unknown mapping 'zonenschein'"},
        {"repeat_zero_count", m + "repeat: {count: 0, child: " + Ball + "}\n", "0,", 1,
         "repeat 'count' in [1, 10000]"},
        {"repeat_fractional_count", m + "repeat: {count: 2.5, child: " + Ball + "}\n", "2.5", 1,
         "whole number"},
        {"repeat_too_many", m + "repeat: {count: 10001, child: " + Ball + "}\n", "10001", 1,
         "in [1, 10000]"},
        {"repeat_zero_scale", m + "repeat: {count: 3, step: {scale: 0}, child: " + Ball + "}\n",
         "0}", 1, "positive factors"},
        {"repeat_singular_step",
         m + "repeat: {count: 3, step: {scale: 1e-200}, child: " + Ball + "}\n", "{scale", 1,
         "invertible"},
        {"repeat_step_overflows",
         m + "repeat: {count: 100, step: {scale: 10}, child: " + Ball + "}\n", "100", 1,
         "representable range"},
        {"repeat_expands_too_far",
         m + "repeat: {count: 10000, child: {repeat: {count: 100, child: " + Ball + "}}}\n",
         "10000", 1, "more than 1000000 scene nodes"},
        {"repeat_unknown_step_key",
         m + "repeat: {count: 3, step: {shift: [1, 0, 0]}, child: " + Ball + "}\n", "shift", 1,
         "shift"},
        {"repeat_duplicate_name",
         m + "blend: [{point: {name: a.1, center: [0, 0, 0], radius: 1}}, {repeat: {count: 2, "
             "child: {point: {name: a, center: [0, 0, 0], radius: 1}}}}]\n",
         "a,", 1, "duplicate name 'a.1'"},
        {"region_auxiliary_without_mapping",
         m + "blend: {auxiliary: {sphere: {center: [0, 0, 0], radius: 2}}, children: [" + Ball +
             "]}\n",
         "{sphere", 1, "needs 'mapping: zonenschein-global'"},
        {"region_unknown_mapping", m + "blend: {mapping: fields, children: [" + Ball + "]}\n",
         "fields", 1, "unknown mapping 'fields'"},
        {"region_undefined_texture", m + "blend: {texture: nope, children: [" + Ball + "]}\n",
         "nope", 1, "undefined texture 'nope'"},
        {"controlled_bad_neighbours",
         m + "controlled: {neighbours: chains, children: [" + Ball + ", " + Ball + "]}\n", "chains",
         1, "chain or ring"},
        {"controlled_reach_alone",
         m + "controlled: {reach: 2, children: [" + Ball + ", " + Ball + "]}\n", "2,", 1,
         "needs 'neighbours"},
        {"controlled_fractional_reach",
         m + "controlled: {neighbours: chain, reach: 1.5, children: [" + Ball + ", " + Ball +
             "]}\n",
         "1.5", 1, "whole number"},
        {"stripes_zero_count",
         "textures: {s: {procedural: stripes, count: 0}}\nmodel: " + Ball + "\n", "0}}", 1,
         "'count' in (0, 4096]"},
        {"stripes_bad_axis", "textures: {s: {procedural: stripes, axis: w}}\nmodel: " + Ball + "\n",
         "w}}", 1, "u or v"},
        {"noise_too_many_octaves",
         "textures: {s: {procedural: noise, octaves: 20}}\nmodel: " + Ball + "\n", "20", 1,
         "in [1, 12]"},
        {"noise_bad_space",
         "textures: {s: {procedural: noise, space: world}}\nmodel: " + Ball + "\n", "world", 1,
         "uv or object"},
        {"unknown_procedural", "textures: {s: {procedural: wood}}\nmodel: " + Ball + "\n", "wood",
         1, "checker, stripes, noise or uv"},
        {"unknown_builtin_file",
         "textures: {t: {file: \"builtin:nope.png\"}}\nmodel: " + Ball + "\n", "\"builtin", 1,
         "no built-in file 'nope.png'"},
    };
}

// 1-based line and column of the nth occurrence of `at` in text.
std::string ExpectedLocation(const BadScene& s) {
    if (s.at.empty()) return "1:1";
    size_t pos = std::string::npos;
    for (int i = 0; i < s.occurrence; ++i)
        pos = s.text.find(s.at, pos == std::string::npos ? 0 : pos + 1);
    if (pos == std::string::npos) return "?";
    const size_t lineStart = s.text.rfind('\n', pos == 0 ? 0 : pos - 1);
    const int line = 1 + static_cast<int>(std::count(s.text.begin(), s.text.begin() + pos, '\n'));
    const int col =
        static_cast<int>(lineStart == std::string::npos || pos == 0 ? pos + 1 : pos - lineStart);
    return std::to_string(line) + ":" + std::to_string(col);
}

class MalformedScene : public ::testing::TestWithParam<BadScene> {};

TEST_P(MalformedScene, ExitsTwoWithFileLineColumn) {
    const BadScene& s = GetParam();
    const std::string dir = test::TempDir();
    test::WriteFile(dir, "garbage.png", "this is not an image");
    const std::string path = test::WriteFile(dir, "scene.yaml", s.text);
    const test::CommandResult r = test::RunBlobtex("check '" + path + "'");
    EXPECT_EQ(r.exitCode, 2) << r.err;
    // A guard against work before the error (an alias bomb expanding, a huge image being
    // allocated), not a speed measurement: a sanitized build on a loaded machine takes ~1 s.
    EXPECT_LT(r.seconds, 20.0);
    EXPECT_TRUE(r.out.empty()) << r.out;
    // Exactly one line.
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    const std::string prefix = "blobtex: " + path + ":";
    ASSERT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
    if (s.occurrence >= 0) {
        EXPECT_EQ(r.err.substr(prefix.size(), r.err.find(": ", prefix.size()) - prefix.size()),
                  ExpectedLocation(s))
            << r.err;
    } else {  // the location is somewhere inside; it must still be LINE:COL
        EXPECT_NE(r.err.find_first_of("0123456789", prefix.size()), std::string::npos) << r.err;
    }
    EXPECT_NE(r.err.find(s.message), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(Table, MalformedScene, ::testing::ValuesIn(Cases()),
                         [](const auto& testInfo) { return testInfo.param.label; });

TEST(SceneFile, MissingFileIsBadInput) {
    const test::CommandResult r = test::RunBlobtex("check /nonexistent/scene.yaml");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err.rfind("blobtex: /nonexistent/scene.yaml: ", 0), 0u) << r.err;
}

TEST(CommandLine, UnknownOptionIsBadUsage) {
    EXPECT_EQ(test::RunBlobtex("check --frobnicate").exitCode, 2);
    EXPECT_EQ(test::RunBlobtex("").exitCode, 2);
    EXPECT_EQ(test::RunBlobtex("examples nosuch").exitCode, 2);
}

}  // namespace
}  // namespace blobtex
