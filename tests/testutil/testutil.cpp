#include "testutil/testutil.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "blobtex/blobtree/surface_projection.h"

namespace blobtex::test {

std::vector<Vec3> SurfacePoints(const Scene& s, int count, uint64_t seed) {
    Rng rng(seed);
    std::vector<Vec3> out;
    const Box box = s.model->SupportBox();
    while (static_cast<int>(out.size()) < count) {
        const auto proj = ProjectOntoSurface(*s.model, s.iso, rng.InBox(box), 0.1);
        if (proj.point) out.push_back(*proj.point);
    }
    return out;
}

std::string ReadAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "blobtex";
    for (char& c : name)
        if (c == '/') c = '_';
    const auto dir = std::filesystem::temp_directory_path() /
                     ("blobtex_test_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir.string();
}

std::string WriteFile(const std::string& dir, const std::string& name, const std::string& text) {
    const std::string path = (std::filesystem::path(dir) / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

CommandResult RunBlobtex(const std::string& args, const std::string& stdinText,
                         const std::string& shellPrefix) {
    const std::string dir = TempDir();
    const std::string in = WriteFile(dir, "stdin.txt", stdinText);
    const std::string out = (std::filesystem::path(dir) / "stdout.txt").string();
    const std::string err = (std::filesystem::path(dir) / "stderr.txt").string();
    const std::string cmd = shellPrefix + "'" + BLOBTEX_CLI_PATH + "' " + args + " <'" + in +
                            "' >'" + out + "' 2>'" + err + "'";
    const auto start = std::chrono::steady_clock::now();
    const int status = std::system(cmd.c_str());
    CommandResult r;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = ReadAll(out);
    r.err = ReadAll(err);
    return r;
}

}  // namespace blobtex::test
