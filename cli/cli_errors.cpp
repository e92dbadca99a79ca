#include "cli_errors.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "blobtex/core/error.h"

namespace blobtex::cli {

namespace {

// CLI11 messages can span lines; the contract is one.
std::string OneLine(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}

// The subcommand chain the user was in, for the help hint: "blobtex render".
std::string CommandPath(const CLI::App& app) {
    std::string path = "blobtex";
    const CLI::App* at = &app;
    for (;;) {
        const CLI::App* next = nullptr;
        for (const CLI::App* sub : at->get_subcommands()) next = sub;
        if (!next) break;
        path += " " + next->get_name();
        at = next;
    }
    return path;
}

}  // namespace

int ReportParseError(const CLI::App& app, const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return const_cast<CLI::App&>(app).exit(e);  // --help
    std::string what = OneLine(e.what());
    if (dynamic_cast<const CLI::RequiredError*>(&e) && what == "A subcommand is required")
        what = "a command is required: check, probe, examples, render, bench, plot or figure";
    std::fprintf(stderr, "blobtex: %s (see `%s --help`)\n", what.c_str(), CommandPath(app).c_str());
    return 2;
}

CLI::Validator FinitePositive() {
    return CLI::Validator(
        [](std::string& s) -> std::string {
            double x;
            try {
                size_t used = 0;
                x = std::stod(s, &used);
                if (used != s.size()) return "expected a number > 0, got '" + s + "'";
            } catch (const std::exception&) {
                return "expected a number > 0, got '" + s + "'";
            }
            if (!std::isfinite(x) || !(x > 0))
                return "expected a finite number > 0, got '" + s + "'";
            return "";
        },
        "FINITE > 0");
}

CLI::Validator NonEmpty(const std::string& what) {
    return CLI::Validator(
        [what](std::string& s) -> std::string {
            return s.empty() ? "expected " + what + ", not an empty string" : "";
        },
        "");
}

void CheckInputFile(const std::string& option, const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (ec || !fs::exists(st)) throw Error(option + " '" + path + "': no such file");
    if (fs::is_directory(st)) throw Error(option + " '" + path + "': a directory, not a file");
    if (!fs::is_regular_file(st))
        throw Error(option + " '" + path + "': not a regular file (a device or a pipe)");
    if (access(path.c_str(), R_OK) != 0) throw Error(option + " '" + path + "': not readable");
}

void CheckOutputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
    namespace fs = std::filesystem;
    std::vector<std::pair<std::string, fs::path>> seen;
    for (const auto& [option, path] : outputs) {
        if (path.empty()) continue;
        std::error_code ec;
        const fs::path full = fs::weakly_canonical(fs::absolute(path), ec);
        const fs::path folder = full.parent_path();
        if (ec || !fs::is_directory(folder, ec))
            throw Error(option + " '" + path + "': no folder '" + folder.string() + "'");
        if (fs::is_directory(full, ec))
            throw Error(option + " '" + path + "': a directory, not a file");
        if (access(folder.c_str(), W_OK) != 0)
            throw Error(option + " '" + path + "': folder '" + folder.string() +
                        "' is not writable");
        for (const auto& [other, otherPath] : seen)
            if (otherPath == full)
                throw Error(option + " '" + path + "': the same file as " + other);
        seen.emplace_back(option, full);
    }
}

}  // namespace blobtex::cli
