// libFuzzer harness: the readers of files a scene names — bulk-skeleton data (CSV, XYZ, PLY;
// the first byte picks the type and the kind) and texture images. Bad data must end in
// blobtex::Error (or, for images, a failed decode) — never a crash or a sanitizer report.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "blobtex/core/error.h"
#include "blobtex/io/bulk_skeletons.h"
#include "blobtex/io/image.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace blobtex;
    if (size == 0) return 0;
    const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
    const char* extensions[] = {".csv", ".xyz", ".ply"};
    const std::string ext = extensions[data[0] % 3];
    const BulkKind kind = (data[0] / 3) % 2 == 0 ? BulkKind::Points : BulkKind::Lines;
    // The reader takes a path, as a scene gives it: one file per process, rewritten each time.
    static const std::string base = "/tmp/blobtex-fuzz-readers-" + std::to_string(getpid());
    const std::string path = base + ext;
    if (FILE* f = std::fopen(path.c_str(), "wb")) {
        std::fwrite(bytes.data(), 1, bytes.size(), f);
        std::fclose(f);
        try {
            const BulkSkeletons b = ReadBulkSkeletons(path, kind);
            for (const Vec3& v : b.from)
                if (!std::isfinite(v.x + v.y + v.z)) __builtin_trap();
        } catch (const Error&) {
        }
        std::remove(path.c_str());
    }
    if (const auto image = DecodeImageBytes(bytes))
        for (float x : image->rgb)
            if (!std::isfinite(x)) __builtin_trap();
    return 0;
}
