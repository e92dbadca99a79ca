#include "blobtex/serve/live_scene.h"

#include <system_error>

#include "blobtex/core/error.h"
#include "blobtex/io/atomic_file.h"
#include "blobtex/io/examples.h"
#include "blobtex/io/scene.h"

namespace blobtex {

std::unique_ptr<LiveScene> LiveScene::FromFile(const std::string& path) {
    std::unique_ptr<LiveScene> live(
        new LiveScene(path, path, SceneBaseDir(path), ReadSceneText(path)));
    if (const auto& problem = live->current_.problem)
        throw Error(problem->message);  // the message already names the file, line and column
    return live;
}

std::unique_ptr<LiveScene> LiveScene::FromText(const std::string& text, const std::string& source) {
    return std::unique_ptr<LiveScene>(new LiveScene("", source, ".", text));
}

std::unique_ptr<LiveScene> LiveScene::FromArgument(const std::string& argument) {
    const std::optional<std::string> name = ExampleNameOf(argument);
    if (!name) return FromFile(argument);
    const Example* e = FindExample(*name);
    if (!e) throw Error("unknown example '" + *name + "' (see `blobtex examples`)");
    return FromText(e->yaml, "<builtin:" + *name + ">");
}

LiveScene::LiveScene(std::string path, std::string source, std::string baseDir, std::string text)
    : path_(std::move(path)), source_(std::move(source)), baseDir_(std::move(baseDir)) {
    std::lock_guard lock(mutex_);
    fileText_ = text;
    fileTime_ = FileTimeLocked();
    SetTextLocked(text);
}

SceneSnapshot LiveScene::Current() const {
    std::lock_guard lock(mutex_);
    return current_;
}

void LiveScene::SetTextLocked(const std::string& text) {
    if (current_.scene && text == current_.text) return;
    current_.text = text;
    ++current_.textVersion;
    current_.unsaved = !path_.empty() && text != fileText_;
    try {
        current_.scene = std::make_shared<const Scene>(ParseScene(text, source_, baseDir_));
        ++current_.version;
        current_.problem.reset();
    } catch (const Error& e) {
        current_.problem = SceneProblem{e.what(), e.Where().line, e.Where().column};
    }
}

SceneSnapshot LiveScene::Edit(const std::string& text) {
    std::lock_guard lock(mutex_);
    SetTextLocked(text);
    return current_;
}

void LiveScene::Save() {
    std::lock_guard lock(mutex_);
    if (path_.empty()) throw Error("a built-in example has no file to save to");
    if (current_.problem) throw Error("not saved: " + current_.problem->message);
    WriteFileAtomically(path_, current_.text);
    fileText_ = current_.text;
    fileTime_ = FileTimeLocked();
    current_.unsaved = false;
}

bool LiveScene::Reload() {
    if (path_.empty()) return false;
    std::lock_guard lock(mutex_);
    const auto time = FileTimeLocked();
    if (time == fileTime_) return false;
    fileTime_ = time;
    std::string text;
    try {
        text = ReadSceneText(path_);
    } catch (const Error&) {
        return false;  // mid-replacement or removed: the next poll tries again
    }
    if (text == fileText_) return false;
    fileText_ = text;
    const uint64_t before = current_.textVersion;
    SetTextLocked(text);
    current_.unsaved = false;
    return current_.textVersion != before;
}

std::filesystem::file_time_type LiveScene::FileTimeLocked() const {
    std::error_code ec;
    const auto t = path_.empty() ? std::filesystem::file_time_type{}
                                 : std::filesystem::last_write_time(path_, ec);
    return ec ? std::filesystem::file_time_type{} : t;
}

}  // namespace blobtex
