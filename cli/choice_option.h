// Options that take one of a few named values: help shows `--intersector segment|sphere|...`
// and a wrong value is named with the choices, never CLI11's internal value map.
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace blobtex::cli {

// `Target` is E or std::optional<E>.
template <class E, class Target>
CLI::Option* AddChoice(CLI::App* cmd, const std::string& flags, Target& target,
                       const std::vector<std::pair<std::string, E>>& choices,
                       const std::string& description) {
    std::string names;
    std::map<std::string, E> byName;
    for (const auto& [name, value] : choices) {
        names += (names.empty() ? "" : "|") + name;
        byName.emplace(name, value);
    }
    CLI::Validator check(
        [byName, names](std::string& value) -> std::string {
            const auto it = byName.find(value);
            if (it == byName.end()) return "'" + value + "' is not one of " + names;
            value = std::to_string(static_cast<long long>(it->second));
            return "";
        },
        "");
    return cmd->add_option(flags, target, description)->transform(check)->type_name(names);
}

}  // namespace blobtex::cli
