// blobtex: modelling, texturing and rendering skeletal implicit surfaces.
// Exit codes: 0 success; 2 bad usage or bad input; 1 anything else.
#include <cstdio>
#include <exception>

#include "blobtex/core/error.h"
#include "commands.h"

namespace blobtex::cli {
int& ExitCode() {
    static int code = 0;
    return code;
}
}  // namespace blobtex::cli

int main(int argc, char** argv) {
    blobtex::cli::ReexecWithHugePages(argv);
    CLI::App app{
        "blobtex: skeletal implicit surfaces with field-interpolated texture mapping\n"
        "(Tigges & Wyvill). Run `blobtex COMMAND --help` for a command's options."};
    app.require_subcommand(1);
    blobtex::cli::RegisterCheck(app);
    blobtex::cli::RegisterProbe(app);
    blobtex::cli::RegisterExamples(app);
    blobtex::cli::RegisterRender(app);
    blobtex::cli::RegisterBench(app);
    blobtex::cli::RegisterPlot(app);
    blobtex::cli::RegisterFigure(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    } catch (const blobtex::Error& e) {
        std::fprintf(stderr, "blobtex: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "blobtex: error: %s\n", e.what());
        return 1;
    }
    return blobtex::cli::ExitCode();
}
