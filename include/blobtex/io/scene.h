// Reading scenes: the strict YAML/JSON scene parser (docs/scene-format.md).
#pragma once

#include <string>

#include "blobtex/core/error.h"
#include "blobtex/scene/scene.h"

namespace blobtex {

// Parses scene text (YAML or JSON). `source` names it in errors; texture paths are relative
// to `baseDir`. Throws Error with file:line:column on any bad input.
Scene ParseScene(const std::string& text, const std::string& source, const std::string& baseDir);

// Reads and parses a scene file. Throws Error if it cannot be read or is bad.
Scene LoadScene(const std::string& path);

}  // namespace blobtex
