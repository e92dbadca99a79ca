// blobtex: modelling, texturing and rendering skeletal implicit surfaces.
// Exit codes: 0 success; 2 bad usage or bad input; 1 anything else.
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "blobtex/core/error.h"
#include "cli_errors.h"
#include "commands.h"

namespace blobtex::cli {
int& ExitCode() {
    static int code = 0;
    return code;
}
}  // namespace blobtex::cli

namespace {
bool IsCommand(CLI::App& app, const std::string& name) {
    for (const CLI::App* sub : app.get_subcommands({}))
        if (sub->get_name() == name) return true;
    return false;
}
}  // namespace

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
    blobtex::cli::RegisterMesh(app);
    blobtex::cli::RegisterServe(app);
    // A first word that names no command (`blobtex rendr`): CLI11 would only say that one is
    // required.
    if (argc > 1 && argv[1][0] != '-' && !IsCommand(app, argv[1])) {
        std::string names;
        for (const CLI::App* sub : app.get_subcommands({}))
            names += (names.empty() ? "" : ", ") + sub->get_name();
        std::fprintf(stderr, "blobtex: unknown command '%s'; expected one of: %s\n",
                     blobtex::EscapeControlCharacters(argv[1]).c_str(), names.c_str());
        return 2;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return blobtex::cli::ReportParseError(app, e);
    } catch (const blobtex::Error& e) {
        std::fprintf(stderr, "blobtex: %s\n", e.what());
        return 2;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr,
                     "blobtex: out of memory (the input asks for more than this machine has)\n");
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "blobtex: error: %s\n", e.what());
        return 1;
    }
    return blobtex::cli::ExitCode();
}
