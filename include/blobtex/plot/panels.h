// Figures made of rendered panels side by side, each captioned below in a small bitmap font
// (upper-case letters, digits and ( ) - . , : / + =), for docs/figures.
#pragma once

#include <string>
#include <vector>

#include "blobtex/attrib/image.h"
#include "blobtex/math/vec.h"

namespace blobtex {

struct Panel {
    Image image;
    std::string caption;  // lower-case letters are drawn upper-case; unknown characters blank
};

// The panels left to right on `background`, `gap` pixels apart and around, each caption
// centred under its panel in glyphs `scale` pixels per font pixel (the font is 5×7).
Image ComposePanels(const std::vector<Panel>& panels, const Vec3& background, int gap = 12,
                    int scale = 2);

// Draws `text` with its top-left corner at (x, y); returns the width drawn, in pixels.
int DrawText(Image& image, const std::string& text, int x, int y, int scale, const Vec3& color);
// The width `text` takes at `scale`.
int TextWidth(const std::string& text, int scale);

}  // namespace blobtex
