// The scene a live explorer shows: its YAML text, the last text that parsed as a scene, and
// the file it came from. Edits that do not parse keep the last good scene (and say where they
// fail); saves write the file whole or not at all; a change on disk is picked up by Reload.
// Thread-safe: the server's request threads and its file watcher share one LiveScene.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "blobtex/scene/scene.h"

namespace blobtex {

// Why a text is not a scene, and where (line and column 0 when the parser names no place).
struct SceneProblem {
    std::string message;
    int line = 0, column = 0;
};

struct SceneSnapshot {
    std::shared_ptr<const Scene> scene;   // the last text that parsed
    uint64_t version = 0;                 // bumped whenever `scene` changes
    std::string text;                     // the current text (it may not parse)
    uint64_t textVersion = 0;             // bumped whenever `text` changes
    std::optional<SceneProblem> problem;  // why `text` is not a scene
    bool unsaved = false;                 // `text` differs from the file's
};

class LiveScene {
  public:
    // A scene file (watched and saved to). Throws Error when it cannot be read or parsed: the
    // explorer starts from a scene that works.
    static std::unique_ptr<LiveScene> FromFile(const std::string& path);
    // A built-in example: edited in memory, never saved.
    static std::unique_ptr<LiveScene> FromText(const std::string& text, const std::string& source);
    // As the other commands read their SCENE argument: a file, a built-in example's name (or
    // `example:NAME`), or the default example when empty.
    static std::unique_ptr<LiveScene> FromArgument(const std::string& argument);

    SceneSnapshot Current() const;
    const std::string& Path() const { return path_; }  // empty for a built-in example
    // The text as the page's editor has it now: parsed, and the scene if it parses.
    SceneSnapshot Edit(const std::string& text);
    // Writes the current text to the file (atomically). Throws Error when there is no file or
    // the text is not a scene (a save never replaces a working file with a broken one).
    void Save();
    // Re-reads the file if it changed on disk since it was last read or written; true if the
    // text changed.
    bool Reload();

  private:
    LiveScene(std::string path, std::string source, std::string baseDir, std::string text);
    void SetTextLocked(const std::string& text);  // parses; mutex_ held
    std::filesystem::file_time_type FileTimeLocked() const;

    const std::string path_, source_, baseDir_;
    mutable std::mutex mutex_;
    SceneSnapshot current_;
    std::string fileText_;  // what the file held when last read or written
    std::filesystem::file_time_type fileTime_{};
};

}  // namespace blobtex
