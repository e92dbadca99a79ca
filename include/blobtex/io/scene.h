// Reading scenes: the strict YAML/JSON scene parser (docs/scene-format.md).
#pragma once

#include <string>

#include "blobtex/core/error.h"
#include "blobtex/scene/scene.h"

namespace blobtex {

// Parses scene text (YAML or JSON). `source` names it in errors; texture paths are relative
// to `baseDir`. Throws Error with file:line:column on any bad input.
Scene ParseScene(const std::string& text, const std::string& source, const std::string& baseDir);

// A scene file's text, refused (Error naming the file) when it is a directory, a device or a
// pipe, larger than a scene may be, or unreadable.
std::string ReadSceneText(const std::string& path);
// The folder a scene file's relative paths start from ("." for a bare file name).
std::string SceneBaseDir(const std::string& path);

// Reads and parses a scene file. Throws Error if it cannot be read or is bad.
Scene LoadScene(const std::string& path);

}  // namespace blobtex
