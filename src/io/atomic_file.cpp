#include "blobtex/io/atomic_file.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace blobtex {

void WriteFileAtomically(const std::string& path, const std::string& contents) {
    const std::filesystem::path target(path);
    std::string name = ".";  // appends, not operator+ chains: g++ 12 warns falsely on those
    name += target.filename().string();
    name += ".tmp";
    name += std::to_string(::getpid());
    const std::filesystem::path tmp = target.parent_path() / name;
    {
        std::ofstream out(tmp, std::ios::binary);
        out << contents;
        if (!out.flush()) {
            std::error_code ec;
            std::filesystem::remove(tmp, ec);
            throw std::runtime_error("cannot write " + path);
        }
    }
    std::filesystem::rename(tmp, target);
}

}  // namespace blobtex
