// The subcommands of the blobtex command line; each lives in its own cmd_*.cpp and only
// fills settings and calls the library (the CLI is glue).
#pragma once

#include <CLI/CLI.hpp>

namespace blobtex::cli {

// The process exit code a subcommand's callback sets (0 unless it says otherwise).
int& ExitCode();

void RegisterCheck(CLI::App& app);
void RegisterProbe(CLI::App& app);
void RegisterExamples(CLI::App& app);
void RegisterRender(CLI::App& app);
void RegisterBench(CLI::App& app);
void RegisterTable1(CLI::App& bench);        // `blobtex bench table1`, under `bench`
void RegisterBenchScale(CLI::App& bench);    // `blobtex bench scale`
void RegisterBenchNodes(CLI::App& bench);    // `blobtex bench nodes`
void RegisterBenchMesh(CLI::App& bench);     // `blobtex bench mesh`
void RegisterBenchQueries(CLI::App& bench);  // `blobtex bench queries`
void RegisterPlot(CLI::App& app);
// Re-executes the process once with glibc's huge-page tunable set (cli/huge_pages.cpp).
void ReexecWithHugePages(char** argv);
void RegisterFigure(CLI::App& app);
void RegisterMesh(CLI::App& app);
void RegisterServe(CLI::App& app);  // `blobtex serve`, the live explorer

}  // namespace blobtex::cli
