#include "blobtex/io/atomic_file.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace blobtex {

void WriteAtomically(const std::string& path,
                     const std::function<void(const std::string& temporaryPath)>& write) {
    const std::filesystem::path target(path);
    std::string name = ".";  // appends, not operator+ chains: g++ 12 warns falsely on those
    name += target.stem().string();
    name += ".tmp";
    name += std::to_string(::getpid());
    name += target.extension().string();
    const std::filesystem::path tmp = target.parent_path() / name;
    try {
        write(tmp.string());
        std::filesystem::rename(tmp, target);
    } catch (...) {
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        throw;
    }
}

void WriteFileAtomically(const std::string& path, const std::string& contents) {
    WriteAtomically(path, [&](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << contents;
        if (!out.flush()) throw std::runtime_error("cannot write " + path);
    });
}

}  // namespace blobtex
