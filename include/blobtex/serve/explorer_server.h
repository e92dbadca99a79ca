// `blobtex serve`: the live explorer's HTTP server (cpp-httplib), bound to the loopback
// interface only. It serves one page (web/explorer/, built into the binary) and a small JSON
// and PNG interface over one LiveScene (docs/serve.md lists the endpoints):
//   GET  /api/state           versions, the parse problem if any, unsaved
//   GET  /api/scene           the current YAML text
//   PUT  /api/scene           new text from the editor: parsed; a problem is a 400 with its place
//   POST /api/save            the current text written to the scene file (atomically)
//   GET  /api/frame?...       a render as PNG, its statistics and camera in headers
//   GET  /api/probe?x&y&...   what lies under a pixel: `blobtex probe`'s object for the hit and
//                             each primitive's eq.-7 path projected into the image
// No request names a path: the server opens only its scene file and the textures it names.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "blobtex/serve/live_scene.h"

namespace blobtex {

struct ServeSettings {
    int port = 0;                 // 0: any free port (the bound one is returned)
    size_t maxBody = 1 << 20;     // bytes; larger requests get 413
    size_t maxWaitingFrames = 4;  // frame requests waiting to render; more get 503
    int threads = 0;              // render threads; 0: all cores
    int maxPixels = 2048 * 2048;  // width × height of one frame, at most
    int maxSpp = 64;
    double watchSeconds = 0.2;  // how often the scene file is checked for changes
};

class ExplorerServer {
  public:
    ExplorerServer(LiveScene& scene, const ServeSettings& settings);
    ~ExplorerServer();
    ExplorerServer(const ExplorerServer&) = delete;
    ExplorerServer& operator=(const ExplorerServer&) = delete;

    // Binds 127.0.0.1 (the port of the settings, or any) and returns the port. Throws Error
    // when it cannot.
    int Bind();
    // Answers requests until Stop() (from another thread or a signal handler's thread).
    void Run();
    void Stop();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace blobtex
