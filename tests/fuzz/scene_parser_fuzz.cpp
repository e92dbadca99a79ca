// libFuzzer harness: the scene parser on arbitrary bytes. Bad input must end in blobtex::Error
// (the CLI's exit 2) — never a crash, a sanitizer report, an other exception or a hang.
#include <cstddef>
#include <cstdint>
#include <string>

#include "blobtex/core/error.h"
#include "blobtex/io/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const blobtex::Scene scene = blobtex::ParseScene(text, "<fuzz>", "/nonexistent");
        (void)scene;
    } catch (const blobtex::Error&) {
    }
    return 0;
}
