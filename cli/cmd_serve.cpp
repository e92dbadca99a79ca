// `blobtex serve [SCENE] [--port P]`: the live explorer (serve/explorer_server.h) on
// http://127.0.0.1:P/ until interrupted (Ctrl-C).
#include <csignal>
#include <cstdio>
#include <thread>

#include "blobtex/serve/explorer_server.h"
#include "commands.h"

namespace blobtex::cli {

namespace {

struct ServeOptions {
    std::string scene;
    ServeSettings settings;
};

// The server stops on SIGINT/SIGTERM: a thread waits for them (sigwait), so nothing but
// Stop() runs on their account.
void Run(const ServeOptions& opt) {
    sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGINT);
    sigaddset(&signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &signals, nullptr);  // before any thread starts: all inherit it
    const std::unique_ptr<LiveScene> live = LiveScene::FromArgument(opt.scene);
    ExplorerServer server(*live, opt.settings);
    const int port = server.Bind();
    std::printf("blobtex: exploring %s at http://127.0.0.1:%d/ (Ctrl-C stops)\n",
                live->Path().empty() ? "a built-in example" : live->Path().c_str(), port);
    std::fflush(stdout);
    std::thread stopper([&] {
        int received = 0;
        sigwait(&signals, &received);
        server.Stop();
    });
    server.Run();
    pthread_kill(stopper.native_handle(), SIGTERM);  // if Run ended on its own
    stopper.join();
}

}  // namespace

void RegisterServe(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "serve",
        "Explore a scene live in the browser: edit, orbit, click to probe (loopback only)");
    auto opt = std::make_shared<ServeOptions>();
    cmd->add_option("scene", opt->scene, "Scene file or built-in example name (default: fig7c)");
    cmd->add_option("--port", opt->settings.port, "Port on 127.0.0.1 (0: any free one)")
        ->check(CLI::Range(0, 65535))
        ->default_val(8765);
    cmd->add_option("--threads", opt->settings.threads, "Render threads (0: all cores)")
        ->check(CLI::Range(0, 1024));
    cmd->callback([opt] { Run(*opt); });
}

}  // namespace blobtex::cli
