// The built-in example scenes (the paper's models), printed by `blobtex examples NAME` and
// used when a command is given no scene. The default is Figure 7(c)'s model.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "blobtex/io/scene.h"

namespace blobtex {

struct Example {
    std::string name;
    std::string description;
    std::string yaml;
};

const std::vector<Example>& Examples();
const Example* FindExample(const std::string& name);
inline constexpr const char* DefaultExampleName = "fig7c";

// Parses a built-in scene; its source is "<builtin:NAME>". Precondition: the name exists.
Scene LoadExample(const std::string& name);

// What a command line names: a file path; "example:NAME"; or, if no such file exists, a bare
// example name. An empty argument means the default example.
Scene LoadSceneArgument(const std::string& argument);
// The example name such an argument means, or nothing when it names a file.
std::optional<std::string> ExampleNameOf(const std::string& argument);

}  // namespace blobtex
