// Legends for debugging images: a strip appended below an AOV image that says what its colours
// mean (a caption, and for the per-primitive AOVs each primitive's name beside its colour),
// drawn with stb's bitmap font so that the image explains itself wherever it is shown.
#pragma once

#include <string>
#include <vector>

#include "blobtex/math/vec.h"

namespace blobtex {

struct LegendEntry {
    std::string label;
    Vec3 color;  // linear RGB
};

// The strip's height for an image `width` pixels wide with these entries (0 for neither a
// caption nor entries). At most MaxLegendEntries entries are shown, then "… and N more".
int LegendHeight(int width, const std::string& caption, const std::vector<LegendEntry>& entries);
inline constexpr size_t MaxLegendEntries = 48;

// Appends the strip below the linear RGB image (width × height, row-major from the top) and
// grows height by LegendHeight.
void AppendLegend(int width, int& height, std::vector<float>& rgb, const std::string& caption,
                  const std::vector<LegendEntry>& entries);

}  // namespace blobtex
