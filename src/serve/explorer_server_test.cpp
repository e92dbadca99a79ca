#include "blobtex/serve/explorer_server.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <ifaddrs.h>
#include <netinet/in.h>
#include <stb_image.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "blobtex/io/examples.h"
#include "blobtex/io/image_output.h"
#include "blobtex/io/scene.h"
#include "blobtex/query/point_report.h"
#include "blobtex/render/camera.h"
#include "blobtex/render/renderer.h"
#include "testutil/testutil.h"

namespace blobtex {
namespace {

using nlohmann::json;

// The default example in a scene file, served on a free port for the test's lifetime.
class ServedScene : public ::testing::Test {
  protected:
    void SetUp() override {
        text_ = FindExample(DefaultExampleName)->yaml;
        path_ = test::WriteFile(test::TempDir(), "scene.yaml", text_);
        live_ = LiveScene::FromFile(path_);
        ServeSettings settings;
        settings.maxBody = 64 * 1024;
        settings.threads = 2;
        settings.watchSeconds = 0.05;
        server_ = std::make_unique<ExplorerServer>(*live_, settings);
        port_ = server_->Bind();
        thread_ = std::thread([this] { server_->Run(); });
        client_ = std::make_unique<httplib::Client>("127.0.0.1", port_);
        client_->set_read_timeout(60, 0);
        for (int i = 0; i < 200 && !client_->Get("/api/state"); ++i)  // until it listens
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    void TearDown() override {
        server_->Stop();
        thread_.join();
    }
    json Json(const httplib::Result& r) const { return json::parse(r->body); }
    // The camera the server framed the scene with (from a small frame's header).
    std::string CameraQuery() {
        const auto r = client_->Get("/api/frame?width=64&height=48&spp=1");
        const json c = json::parse(r->get_header_value("X-Blobtex-Camera"));
        const auto v = [&](const char* k) {
            return std::to_string(c[k][0].get<double>()) + "," +
                   std::to_string(c[k][1].get<double>()) + "," +
                   std::to_string(c[k][2].get<double>());
        };
        camera_.eye = {c["eye"][0], c["eye"][1], c["eye"][2]};
        camera_.target = {c["target"][0], c["target"][1], c["target"][2]};
        camera_.up = {c["up"][0], c["up"][1], c["up"][2]};
        camera_.fov = c["fov"];
        return "eye=" + v("eye") + "&target=" + v("target") + "&up=" + v("up") +
               "&fov=" + std::to_string(camera_.fov);
    }

    std::string text_, path_;
    std::unique_ptr<LiveScene> live_;
    std::unique_ptr<ExplorerServer> server_;
    std::thread thread_;
    int port_ = 0;
    std::unique_ptr<httplib::Client> client_;
    Camera camera_;
};

TEST_F(ServedScene, ServesThePageAndNothingByPath) {
    const auto page = client_->Get("/");
    ASSERT_TRUE(page);
    EXPECT_EQ(page->status, 200);
    EXPECT_NE(page->body.find("<canvas id=\"frame\""), std::string::npos);
    EXPECT_EQ(client_->Get("/explorer.js")->status, 200);
    EXPECT_EQ(client_->Get("/explorer.css")->status, 200);
    for (const char* path : {"/scene.yaml", "/../CMakeLists.txt", "/%2e%2e/%2e%2e/etc/passwd",
                             "/api/../explorer.js/..", "/fig7.png", "/api/scene/x"})
        EXPECT_EQ(client_->Get(path)->status, 404) << path;
}

TEST_F(ServedScene, AFrameIsTheRenderOfTheSameSettings) {
    const auto r = client_->Get("/api/frame?width=80&height=60&spp=2&mapping=direct&aov=none");
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200) << r->body;
    EXPECT_EQ(r->get_header_value("Content-Type"), "image/png");
    int w = 0, h = 0, n = 0;
    unsigned char* pixels =
        stbi_load_from_memory(reinterpret_cast<const unsigned char*>(r->body.data()),
                              static_cast<int>(r->body.size()), &w, &h, &n, 3);
    ASSERT_NE(pixels, nullptr);
    stbi_image_free(pixels);
    EXPECT_EQ(w, 80);
    EXPECT_EQ(h, 60);
    const json stats = json::parse(r->get_header_value("X-Blobtex-Stats"));
    EXPECT_EQ(stats["camera_rays"].get<uint64_t>(), 80u * 60u * 2u);
    // The same frame rendered here, byte for byte (the renderer is deterministic).
    const Scene scene = ParseScene(text_, path_, ".");
    RenderSettings rs;
    rs.width = 80;
    rs.height = 60;
    rs.spp = 2;
    rs.mapping = MappingMode::Direct;
    const RenderResult local = Render(scene, rs);
    const std::vector<unsigned char> png = EncodeImagePng(80, 60, local.rgb);
    EXPECT_EQ(r->body, std::string(png.begin(), png.end()));
    // `shrink` divides the scene's own image size (480 × 640 here).
    const auto small = client_->Get("/api/frame?shrink=4&spp=1");
    ASSERT_EQ(small->status, 200);
    ASSERT_NE(stbi_info_from_memory(reinterpret_cast<const unsigned char*>(small->body.data()),
                                    static_cast<int>(small->body.size()), &w, &h, &n),
              0);
    EXPECT_EQ(w, scene.image.width / 4);
    EXPECT_EQ(h, scene.image.height / 4);
}

TEST_F(ServedScene, AParseErrorKeepsTheLastSceneAndSaysWhere) {
    const uint64_t before = Json(client_->Get("/api/state"))["version"];
    // Line 3 holds the bad value.
    const auto r = client_->Put(
        "/api/scene", "camera: {auto: true}\nmodel:\n  point: {center: [0, 0], radius: 1}\n",
        "text/yaml");
    ASSERT_EQ(r->status, 400);
    const json s = Json(r);
    ASSERT_FALSE(s["problem"].is_null());
    EXPECT_EQ(s["problem"]["line"], 3);
    EXPECT_GT(s["problem"]["column"].get<int>(), 0);
    EXPECT_EQ(s["version"].get<uint64_t>(), before);
    EXPECT_EQ(client_->Get("/api/frame?width=16&height=12&spp=1")->status, 200);
    EXPECT_EQ(client_->Post("/api/save", "", "text/plain")->status, 409);
    EXPECT_EQ(test::ReadAll(path_), text_);
}

TEST_F(ServedScene, AnEditRendersAndASaveWritesTheFile) {
    std::string edited = text_;
    ASSERT_NE(edited.find("\niso: 0.5\n"), std::string::npos);
    edited.replace(edited.find("\niso: 0.5\n"), 10, "\niso: 0.45\n");
    const auto r = client_->Put("/api/scene", edited, "text/yaml");
    ASSERT_EQ(r->status, 200) << r->body;
    EXPECT_TRUE(Json(r)["unsaved"].get<bool>());
    EXPECT_EQ(test::ReadAll(path_), text_);
    ASSERT_EQ(client_->Post("/api/save", "", "text/plain")->status, 200);
    EXPECT_EQ(test::ReadAll(path_), edited);
    EXPECT_FALSE(Json(client_->Get("/api/state"))["unsaved"].get<bool>());
    for (const auto& entry :
         std::filesystem::directory_iterator(std::filesystem::path(path_).parent_path()))
        EXPECT_EQ(entry.path().filename(), "scene.yaml") << "a temporary was left behind";
}

TEST_F(ServedScene, AChangeOnDiskIsPickedUp) {
    const json before = Json(client_->Get("/api/state"));
    std::string changed = text_;
    changed.replace(changed.find("\niso: 0.5\n"), 10, "\niso: 0.4\n");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // a later modification time
    test::WriteFile(std::filesystem::path(path_).parent_path().string(), "scene.yaml", changed);
    json after;
    for (int i = 0; i < 200; ++i) {
        after = Json(client_->Get("/api/state"));
        if (after["version"] != before["version"]) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_GT(after["version"].get<uint64_t>(), before["version"].get<uint64_t>());
    EXPECT_EQ(client_->Get("/api/scene")->body, changed);
}

TEST_F(ServedScene, AProbeIsThePointUnderThePixelDescribed) {
    const std::string view = CameraQuery();
    const int width = 640, height = 480;
    const double x = 320.5, y = 250.5;
    const auto r = client_->Get("/api/probe?x=" + std::to_string(x) + "&y=" + std::to_string(y) +
                                "&width=640&height=480&mapping=field&" + view);
    ASSERT_EQ(r->status, 200) << r->body;
    const json a = Json(r);
    ASSERT_TRUE(a["hit"].get<bool>());
    const json& p = a["probe"];
    const Vec3 point(p["point"][0], p["point"][1], p["point"][2]);
    const Scene scene = ParseScene(text_, path_, ".");
    const CompiledField field(*scene.model, scene.iso);
    // On the surface, and on the pixel's ray.
    EXPECT_NEAR(field.Value(point), scene.iso, 1e-6);
    const PinholeCamera camera(camera_, width, height);
    const auto back = camera.Project(point);
    ASSERT_TRUE(back);
    EXPECT_NEAR(back->x, x, 1e-6);
    EXPECT_NEAR(back->y, y, 1e-6);
    // What `blobtex probe` prints for that point, number for number.
    const TextureMapper mapper(*scene.model, scene.primitives, scene.textures, scene.iso,
                               MappingMode::Field, {},
                               AuxiliaryMappingOf(scene, AuxiliaryWeight::Linear), &field);
    EXPECT_EQ(p.dump(), json(DescribePoint(field, mapper, point)).dump());
    // One path per primitive with weight, starting at the clicked pixel.
    ASSERT_EQ(a["trajectories"].size(), p["primitives"].size());
    for (const json& t : a["trajectories"]) {
        ASSERT_FALSE(t["points"].empty());
        EXPECT_NEAR(t["points"][0][0].get<double>(), x, 1e-6);
        EXPECT_NEAR(t["points"][0][1].get<double>(), y, 1e-6);
    }
    // A pixel of sky hits nothing.
    const auto miss = client_->Get("/api/probe?x=1&y=1&width=640&height=480&" + view);
    EXPECT_FALSE(Json(miss)["hit"].get<bool>());
}

TEST_F(ServedScene, BadRequestsGetAFourHundred) {
    for (const char* q :
         {"/api/frame?width=0", "/api/frame?width=abc", "/api/frame?width=1e400",
          "/api/frame?width=5000&height=5000", "/api/frame?spp=65", "/api/frame?mapping=magic",
          "/api/frame?aov=../../etc", "/api/frame?eye=1,2",
          "/api/frame?eye=0,0,1&target=0,0,1&up=0,1,0&fov=40",
          "/api/frame?eye=nan,0,0&target=0,0,0&up=0,1,0&fov=40", "/api/probe?x=1&y=1",
          "/api/probe?x=-1&y=1&width=10&height=10&eye=0,0,5&target=0,0,0&up=0,1,0&fov=40",
          "/api/frame?width=10.5"}) {
        const auto r = client_->Get(q);
        ASSERT_TRUE(r) << q;
        EXPECT_EQ(r->status, 400) << q << " " << r->body;
        EXPECT_FALSE(Json(r)["error"].get<std::string>().empty()) << q;
    }
    EXPECT_EQ(client_->Put("/api/scene", std::string(65 * 1024, '#'), "text/yaml")->status, 413);
    EXPECT_EQ(client_->Delete("/api/scene")->status, 404);
    // A request for another host name (DNS rebinding) is refused.
    httplib::Headers other = {{"Host", "evil.example:" + std::to_string(port_)}};
    EXPECT_EQ(client_->Get("/api/state", other)->status, 403);
    EXPECT_EQ(test::ReadAll(path_), text_);
}

TEST_F(ServedScene, ARandomBarrageLeavesTheServerUpAndTheFileAlone) {
    std::mt19937 rng(7);
    const std::vector<std::string> paths = {"/api/frame",        "/api/probe", "/api/scene",
                                            "/api/save",         "/api/state", "/",
                                            "/../../etc/passwd", "/api/%00"};
    const std::vector<std::string> values = {
        "1",   "-1",    "0",     "1e308",     "nan",     "inf",
        "abc", "3,4",   "1,2,3", "0,0,1e300", "../../x", std::string(3000, '9'),
        "%00", "field", "uv"};
    const std::vector<std::string> keys = {"width",  "height", "spp", "mapping", "aov", "eye",
                                           "target", "up",     "fov", "x",       "y"};
    const std::vector<std::string> bodies = {"",
                                             "model: {point: {center: [0,0,0], radius: -1}}",
                                             "{",
                                             "\t\t",
                                             std::string(70 * 1024, 'a'),
                                             "[1, 2",
                                             "model: !!binary AAAA",
                                             "camera: [1e999]"};
    bool saved = false;
    for (int i = 0; i < 100; ++i) {
        std::string path = paths[rng() % paths.size()] + "?";
        for (int k = rng() % 5; k > 0; --k)
            path += keys[rng() % keys.size()] + "=" + values[rng() % values.size()] + "&";
        if (path.find("width") == std::string::npos) path += "width=8&height=6&spp=1";
        const std::string& body = bodies[rng() % bodies.size()];
        const unsigned method = rng() % 4;
        httplib::Result r = method == 0   ? client_->Get(path)
                            : method == 1 ? client_->Put(path, body, "text/yaml")
                            : method == 2 ? client_->Post(path, body, "text/yaml")
                                          : client_->Delete(path);
        ASSERT_TRUE(r) << "no answer to request " << i << ": " << path;
        EXPECT_LT(r->status, 500) << path << " " << r->body;
        if (path.rfind("/api/save", 0) == 0 && r->status == 200) saved = true;
    }
    EXPECT_EQ(client_->Get("/api/state")->status, 200);
    if (!saved) {
        EXPECT_EQ(test::ReadAll(path_), text_);
    }
}

TEST_F(ServedScene, ANewerFrameCancelsTheOneRendering) {
    httplib::Client slow("127.0.0.1", port_);
    slow.set_read_timeout(120, 0);
    int slowStatus = 0;
    std::thread big(
        [&] { slowStatus = slow.Get("/api/frame?width=2048&height=2048&spp=64")->status; });
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // it is rendering
    const auto start = std::chrono::steady_clock::now();
    const auto r = client_->Get("/api/frame?width=32&height=24&spp=1");
    const double waited =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    big.join();
    EXPECT_EQ(r->status, 200);
    EXPECT_EQ(slowStatus, 409);
    // The big frame takes minutes; being cancelled, it gave way within a few rows.
    EXPECT_LT(waited, 30.0);
}

// A port in use is an error, not a port shared with the other explorer.
TEST_F(ServedScene, APortInUseIsRefused) {
    ServeSettings settings;
    settings.port = port_;
    ExplorerServer second(*live_, settings);
    EXPECT_THROW(second.Bind(), Error);
}

// The server listens on the loopback interface only: its port on any other address of this
// machine refuses connections.
TEST_F(ServedScene, ListensOnLoopbackOnly) {
    ifaddrs* list = nullptr;
    ASSERT_EQ(getifaddrs(&list), 0);
    int tried = 0;
    for (ifaddrs* a = list; a; a = a->ifa_next) {
        if (!a->ifa_addr || a->ifa_addr->sa_family != AF_INET) continue;
        char name[INET_ADDRSTRLEN];
        inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(a->ifa_addr)->sin_addr, name,
                  sizeof name);
        if (std::string(name).rfind("127.", 0) == 0) continue;
        httplib::Client other(name, port_);
        other.set_connection_timeout(1, 0);
        EXPECT_FALSE(other.Get("/api/state")) << "answered on " << name;
        ++tried;
    }
    freeifaddrs(list);
    if (tried == 0) GTEST_SKIP() << "this machine has no address but loopback";
}

}  // namespace
}  // namespace blobtex
