#include "blobtex/serve/explorer_server.h"

#include <httplib.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <limits>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "blobtex/core/error.h"
#include "blobtex/io/embedded_files.h"
#include "blobtex/io/image_output.h"
#include "blobtex/query/point_queries.h"
#include "blobtex/query/point_report.h"
#include "blobtex/render/camera.h"
#include "blobtex/render/model_tracer.h"
#include "blobtex/render/polynomial_span.h"
#include "blobtex/render/renderer.h"
#include "blobtex/serve/frame_scheduler.h"

namespace blobtex {

namespace {

using Json = nlohmann::ordered_json;

// A request the server will not answer: a 4xx with this message.
struct BadRequest {
    int status;
    std::string message;
};

Json JsonOf(const Vec3& v) { return Json::array({v.x, v.y, v.z}); }

void Reply(httplib::Response& res, int status, const Json& body) {
    res.status = status;
    res.set_content(body.dump(), "application/json");
}

// A query parameter as a finite number in [lo, hi]; `fallback` when absent.
double Number(const httplib::Request& req, const std::string& name, double lo, double hi,
              std::optional<double> fallback = std::nullopt) {
    if (!req.has_param(name)) {
        if (fallback) return *fallback;
        throw BadRequest{400, "missing parameter '" + name + "'"};
    }
    const std::string text = req.get_param_value(name);
    double v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v) || v < lo ||
        v > hi)
        throw BadRequest{400, "parameter '" + name + "' must be a number in [" +
                                  std::to_string(lo) + ", " + std::to_string(hi) + "]"};
    return v;
}

int Integer(const httplib::Request& req, const std::string& name, int lo, int hi, int fallback) {
    const double v = Number(req, name, lo, hi, fallback);
    if (v != std::floor(v)) throw BadRequest{400, "parameter '" + name + "' must be an integer"};
    return static_cast<int>(v);
}

// "x,y,z" with each coordinate finite and of moderate size (scene units).
Vec3 Point(const httplib::Request& req, const std::string& name) {
    const std::string text = req.get_param_value(name);
    Vec3 v;
    const char* p = text.data();
    const char* end = text.data() + text.size();
    for (int k = 0; k < 3; ++k) {
        const auto [next, ec] = std::from_chars(p, end, v[k]);
        const bool last = k == 2;
        if (ec != std::errc() || !std::isfinite(v[k]) || std::abs(v[k]) > 1e9 ||
            (last ? next != end : (next == end || *next != ',')))
            throw BadRequest{400, "parameter '" + name + "' must be three numbers 'x,y,z'"};
        p = next + (last ? 0 : 1);
    }
    return v;
}

// The view a request names (eye, target, up, fov: all or none), or nothing for the scene's.
std::optional<Camera> RequestedCamera(const httplib::Request& req) {
    const bool any = req.has_param("eye") || req.has_param("target") || req.has_param("up") ||
                     req.has_param("fov");
    if (!any) return std::nullopt;
    Camera c;
    c.eye = Point(req, "eye");
    c.target = Point(req, "target");
    c.up = Point(req, "up");
    c.fov = Number(req, "fov", 1, 170);
    const Vec3 forward = c.target - c.eye;
    if (glm::length(forward) < 1e-9 ||
        glm::length(glm::cross(forward, c.up)) < 1e-9 * glm::length(forward) * glm::length(c.up))
        throw BadRequest{400, "the camera's eye, target and up must span a view"};
    return c;
}

template <class E>
E Choice(const httplib::Request& req, const std::string& name, const NamedChoices<E>& names,
         E fallback) {
    if (!req.has_param(name)) return fallback;
    const std::string value = req.get_param_value(name);
    std::string all;
    for (const auto& [word, e] : names) {
        if (word == value) return e;
        all += (all.empty() ? "" : ", ") + word;
    }
    throw BadRequest{400, "parameter '" + name + "' must be one of: " + all};
}

Json CameraJson(const Camera& c) {
    return {
        {"eye", JsonOf(c.eye)}, {"target", JsonOf(c.target)}, {"up", JsonOf(c.up)}, {"fov", c.fov}};
}

Json StatsJson(const RenderStats& stats) {
    Json out = Json::object();
    for (const StatField& f : FieldsOf(stats))
        std::visit([&](const auto& v) { out[f.name] = v; }, f.value);
    return out;
}

// What a probe needs of one version of the scene, built on the first probe of that version.
struct ProbeTools {
    std::shared_ptr<const Scene> scene;
    uint64_t version;
    PointQueries queries;
    PolynomialSpans spans;
    TracePlan plan;
    explicit ProbeTools(std::shared_ptr<const Scene> s, uint64_t v)
        : scene(std::move(s)),
          version(v),
          queries(*scene),
          spans(queries.Field()),
          plan(*scene->model, queries.Field(), spans, FieldEvaluator::Compiled) {}
};

// Page files, by the only names the server answers (never a path from the request).
struct PageFile {
    const char* route;
    const char* embedded;
    const char* type;
};
constexpr PageFile PageFiles[] = {
    {"/", "explorer.html", "text/html; charset=utf-8"},
    {"/explorer.js", "explorer.js", "text/javascript; charset=utf-8"},
    {"/explorer.css", "explorer.css", "text/css; charset=utf-8"},
};

}  // namespace

struct ExplorerServer::Impl {
    LiveScene& live;
    ServeSettings settings;
    httplib::Server http;
    FrameScheduler frames;
    int port = 0;
    std::mutex toolsMutex;
    std::shared_ptr<ProbeTools> tools;
    std::thread watcher;
    std::mutex watchMutex;
    std::condition_variable watchWake;
    bool stopping = false;

    Impl(LiveScene& l, const ServeSettings& options)
        : live(l), settings(options), frames(options.maxWaitingFrames) {
        http.set_payload_max_length(settings.maxBody);
        // Small answers go out at once: with Nagle's algorithm a header-then-body reply waits for
        // the browser's delayed acknowledgement (about 40 ms a request).
        http.set_tcp_nodelay(true);
        // SO_REUSEADDR for a quick restart, but not httplib's default SO_REUSEPORT: with it a
        // second explorer on the same port would bind too and take half the requests.
        http.set_socket_options([](socket_t sock) {
            int yes = 1;
            setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
        });
        http.set_read_timeout(5, 0);
        http.set_write_timeout(5, 0);
        http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
            return CheckHost(req, res);
        });
        http.set_exception_handler(
            [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
                std::string message = "internal error";
                try {
                    std::rethrow_exception(ep);
                } catch (const BadRequest& b) {
                    Reply(res, b.status, {{"error", b.message}});
                    return;
                } catch (const Error& e) {  // the scene asks for more than it may (bad input)
                    Reply(res, 400, {{"error", e.what()}});
                    return;
                } catch (const std::exception& e) {
                    message = e.what();
                } catch (...) {
                }
                Reply(res, 500, {{"error", message}});
            });
        http.set_error_handler([](const httplib::Request&, httplib::Response& res) {
            if (res.body.empty())
                Reply(res, res.status, {{"error", "HTTP status " + std::to_string(res.status)}});
        });
        for (const PageFile& f : PageFiles)
            http.Get(f.route, [f](const httplib::Request&, httplib::Response& res) {
                const auto bytes = EmbeddedFile(f.embedded);
                if (!bytes) throw BadRequest{404, "no such page"};
                res.set_header("Cache-Control", "no-store");
                res.set_content(std::string(*bytes), f.type);
            });
        http.Get("/api/state", [this](const httplib::Request&, httplib::Response& res) {
            Reply(res, 200, StateJson(live.Current()));
        });
        http.Get("/api/scene", [this](const httplib::Request&, httplib::Response& res) {
            res.set_content(live.Current().text, "text/yaml; charset=utf-8");
        });
        http.Put("/api/scene", [this](const httplib::Request& req, httplib::Response& res) {
            const SceneSnapshot s = live.Edit(req.body);
            Reply(res, s.problem ? 400 : 200, StateJson(s));
        });
        http.Post("/api/save", [this](const httplib::Request&, httplib::Response& res) {
            try {
                live.Save();
            } catch (const Error& e) {
                throw BadRequest{409, e.what()};
            }
            Reply(res, 200, StateJson(live.Current()));
        });
        http.Get("/api/frame",
                 [this](const httplib::Request& req, httplib::Response& res) { Frame(req, res); });
        http.Get("/api/probe",
                 [this](const httplib::Request& req, httplib::Response& res) { Probe(req, res); });
    }

    // Only requests addressed to the loopback name the server was started on: a page of
    // another site that resolves its own name to 127.0.0.1 (DNS rebinding) is refused.
    httplib::Server::HandlerResponse CheckHost(const httplib::Request& req,
                                               httplib::Response& res) const {
        const std::string host = req.get_header_value("Host");
        const std::string suffix = ":" + std::to_string(port);
        if (host == "127.0.0.1" + suffix || host == "localhost" + suffix)
            return httplib::Server::HandlerResponse::Unhandled;
        Reply(res, 403, {{"error", "requests must be addressed to 127.0.0.1" + suffix}});
        return httplib::Server::HandlerResponse::Handled;
    }

    Json StateJson(const SceneSnapshot& s) const {
        const std::string source = s.scene ? s.scene->source : "";
        Json out = {{"file", live.Path().empty() ? source : live.Path()},
                    {"file_backed", !live.Path().empty()},
                    {"version", s.version},
                    {"text_version", s.textVersion},
                    {"unsaved", s.unsaved},
                    {"problem", nullptr}};
        if (s.scene)
            out["image"] = {{"width", s.scene->image.width},
                            {"height", s.scene->image.height},
                            {"spp", s.scene->image.spp}};
        if (s.problem)
            out["problem"] = {{"message", s.problem->message},
                              {"line", s.problem->line},
                              {"column", s.problem->column}};
        return out;
    }

    void Frame(const httplib::Request& req, httplib::Response& res) {
        const SceneSnapshot snapshot = live.Current();
        if (!snapshot.scene) throw BadRequest{409, "the scene does not parse yet"};
        const Scene& scene = *snapshot.scene;
        RenderSettings rs;
        // `shrink` divides the scene's own image size: a page can ask for its first coarse
        // frame before it knows that size.
        const int shrink = Integer(req, "shrink", 1, 64, 1);
        rs.width = Integer(req, "width", 1, 4096, std::max(1, scene.image.width / shrink));
        rs.height = Integer(req, "height", 1, 4096, std::max(1, scene.image.height / shrink));
        if (static_cast<long long>(rs.width) * rs.height > settings.maxPixels)
            throw BadRequest{
                400, "a frame has at most " + std::to_string(settings.maxPixels) + " pixels"};
        rs.spp = Integer(req, "spp", 1, settings.maxSpp, scene.image.spp);
        rs.threads = settings.threads;
        rs.timeTexturing = true;  // the page shows the texturing share
        rs.mapping =
            Choice(req, "mapping", MappingModeNames(), scene.mapping.value_or(MappingMode::Field));
        rs.aov = Choice(req, "aov", AovNames(), Aov::None);
        rs.camera = RequestedCamera(req);
        RenderResult frame;
        const auto outcome = frames.Run([&](const std::function<bool()>& cancelled) {
            rs.cancelled = cancelled;
            frame = Render(scene, rs);
        });
        if (outcome == FrameScheduler::Outcome::Busy)
            throw BadRequest{503, "too many frames waiting"};
        if (outcome == FrameScheduler::Outcome::Superseded || frame.cancelled)
            throw BadRequest{409, "superseded by a newer frame"};
        const std::vector<unsigned char> png = EncodeImagePng(frame.width, frame.height, frame.rgb);
        res.set_header("X-Blobtex-Camera", CameraJson(frame.camera).dump());
        res.set_header("X-Blobtex-Stats", StatsJson(frame.stats).dump());
        res.set_header("X-Blobtex-Version", std::to_string(snapshot.version));
        res.set_header("Cache-Control", "no-store");
        res.set_content(std::string(png.begin(), png.end()), "image/png");
    }

    std::shared_ptr<ProbeTools> ToolsFor(const SceneSnapshot& s) {
        std::lock_guard lock(toolsMutex);
        if (!tools || tools->version != s.version)
            tools = std::make_shared<ProbeTools>(s.scene, s.version);
        return tools;
    }

    void Probe(const httplib::Request& req, httplib::Response& res) {
        const SceneSnapshot snapshot = live.Current();
        if (!snapshot.scene) throw BadRequest{409, "the scene does not parse yet"};
        const int width = Integer(req, "width", 1, 4096, 0);
        const int height = Integer(req, "height", 1, 4096, 0);
        const double x = Number(req, "x", 0, width), y = Number(req, "y", 0, height);
        const std::optional<Camera> view = RequestedCamera(req);
        if (!view) throw BadRequest{400, "a probe needs the frame's camera (eye, target, up, fov)"};
        const MappingMode mode = Choice(req, "mapping", MappingModeNames(),
                                        snapshot.scene->mapping.value_or(MappingMode::Field));
        const std::shared_ptr<ProbeTools> t = ToolsFor(snapshot);
        const PinholeCamera camera(*view, width, height);
        const Ray ray = camera.Generate(x, y);
        ModelTracer tracer(t->plan, Intersector::Polynomial);
        const std::optional<Hit> hit =
            tracer.Intersect(ray, 0, std::numeric_limits<double>::infinity());
        Json out = {{"version", snapshot.version}, {"hit", hit.has_value()}};
        if (hit) {
            out["probe"] = DescribePoint(t->queries.Field(), t->queries.Mapper(mode), hit->point);
            Json paths = Json::array();
            for (const Json& p : out["probe"]["primitives"]) {
                const auto index = t->queries.FindPrimitive(p["name"].get<std::string>());
                if (!index) continue;
                Json image = Json::array();
                for (const Vec3& q : t->queries.Trajectory(hit->point, *index))
                    if (const auto xy = camera.Project(q)) image.push_back({xy->x, xy->y});
                paths.push_back({{"name", p["name"]}, {"points", image}});
            }
            out["trajectories"] = paths;
        }
        Reply(res, 200, out);
    }

    void Watch() {
        std::unique_lock lock(watchMutex);
        const auto period = std::chrono::duration<double>(settings.watchSeconds);
        while (!watchWake.wait_for(lock, period, [this] { return stopping; })) live.Reload();
    }
};

ExplorerServer::ExplorerServer(LiveScene& scene, const ServeSettings& settings)
    : impl_(std::make_unique<Impl>(scene, settings)) {}

ExplorerServer::~ExplorerServer() { Stop(); }

int ExplorerServer::Bind() {
    Impl& s = *impl_;
    const bool bound = s.settings.port == 0 ? (s.port = s.http.bind_to_any_port("127.0.0.1")) > 0
                                            : s.http.bind_to_port("127.0.0.1", s.settings.port);
    if (!bound)
        throw Error("cannot listen on 127.0.0.1:" + std::to_string(s.settings.port) +
                    " (in use? try --port 0)");
    if (s.settings.port != 0) s.port = s.settings.port;
    return s.port;
}

void ExplorerServer::Run() {
    Impl& s = *impl_;
    if (!s.live.Path().empty()) s.watcher = std::thread([&s] { s.Watch(); });
    s.http.listen_after_bind();
}

void ExplorerServer::Stop() {
    Impl& s = *impl_;
    {
        std::lock_guard lock(s.watchMutex);
        s.stopping = true;
    }
    s.watchWake.notify_all();
    s.http.stop();
    if (s.watcher.joinable()) s.watcher.join();
}

}  // namespace blobtex
