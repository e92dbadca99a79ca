#include "blobtex/plot/panels.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <map>

namespace blobtex {

namespace {

// 5×7 glyphs, top row first; '#' is ink.
const std::map<char, std::array<const char*, 7>>& Font() {
    static const std::map<char, std::array<const char*, 7>> font = {
        {'A', {" ### ", "#   #", "#   #", "#####", "#   #", "#   #", "#   #"}},
        {'B', {"#### ", "#   #", "#   #", "#### ", "#   #", "#   #", "#### "}},
        {'C', {" ####", "#    ", "#    ", "#    ", "#    ", "#    ", " ####"}},
        {'D', {"#### ", "#   #", "#   #", "#   #", "#   #", "#   #", "#### "}},
        {'E', {"#####", "#    ", "#    ", "#### ", "#    ", "#    ", "#####"}},
        {'F', {"#####", "#    ", "#    ", "#### ", "#    ", "#    ", "#    "}},
        {'G', {" ####", "#    ", "#    ", "#  ##", "#   #", "#   #", " ####"}},
        {'H', {"#   #", "#   #", "#   #", "#####", "#   #", "#   #", "#   #"}},
        {'I', {"#####", "  #  ", "  #  ", "  #  ", "  #  ", "  #  ", "#####"}},
        {'J', {"  ###", "   # ", "   # ", "   # ", "   # ", "#  # ", " ##  "}},
        {'K', {"#   #", "#  # ", "# #  ", "##   ", "# #  ", "#  # ", "#   #"}},
        {'L', {"#    ", "#    ", "#    ", "#    ", "#    ", "#    ", "#####"}},
        {'M', {"#   #", "## ##", "# # #", "# # #", "#   #", "#   #", "#   #"}},
        {'N', {"#   #", "##  #", "# # #", "#  ##", "#   #", "#   #", "#   #"}},
        {'O', {" ### ", "#   #", "#   #", "#   #", "#   #", "#   #", " ### "}},
        {'P', {"#### ", "#   #", "#   #", "#### ", "#    ", "#    ", "#    "}},
        {'Q', {" ### ", "#   #", "#   #", "#   #", "# # #", "#  # ", " ## #"}},
        {'R', {"#### ", "#   #", "#   #", "#### ", "# #  ", "#  # ", "#   #"}},
        {'S', {" ####", "#    ", "#    ", " ### ", "    #", "    #", "#### "}},
        {'T', {"#####", "  #  ", "  #  ", "  #  ", "  #  ", "  #  ", "  #  "}},
        {'U', {"#   #", "#   #", "#   #", "#   #", "#   #", "#   #", " ### "}},
        {'V', {"#   #", "#   #", "#   #", "#   #", " # # ", " # # ", "  #  "}},
        {'W', {"#   #", "#   #", "#   #", "# # #", "# # #", "## ##", "#   #"}},
        {'X', {"#   #", "#   #", " # # ", "  #  ", " # # ", "#   #", "#   #"}},
        {'Y', {"#   #", "#   #", " # # ", "  #  ", "  #  ", "  #  ", "  #  "}},
        {'Z', {"#####", "    #", "   # ", "  #  ", " #   ", "#    ", "#####"}},
        {'0', {" ### ", "#   #", "#  ##", "# # #", "##  #", "#   #", " ### "}},
        {'1', {"  #  ", " ##  ", "  #  ", "  #  ", "  #  ", "  #  ", " ### "}},
        {'2', {" ### ", "#   #", "    #", "   # ", "  #  ", " #   ", "#####"}},
        {'3', {"#### ", "    #", "    #", " ### ", "    #", "    #", "#### "}},
        {'4', {"   # ", "  ## ", " # # ", "#  # ", "#####", "   # ", "   # "}},
        {'5', {"#####", "#    ", "#### ", "    #", "    #", "#   #", " ### "}},
        {'6', {" ### ", "#    ", "#    ", "#### ", "#   #", "#   #", " ### "}},
        {'7', {"#####", "    #", "   # ", "  #  ", "  #  ", "  #  ", "  #  "}},
        {'8', {" ### ", "#   #", "#   #", " ### ", "#   #", "#   #", " ### "}},
        {'9', {" ### ", "#   #", "#   #", " ####", "    #", "    #", " ### "}},
        {'(', {"   # ", "  #  ", " #   ", " #   ", " #   ", "  #  ", "   # "}},
        {')', {" #   ", "  #  ", "   # ", "   # ", "   # ", "  #  ", " #   "}},
        {'-', {"     ", "     ", "     ", "#####", "     ", "     ", "     "}},
        {'.', {"     ", "     ", "     ", "     ", "     ", " ##  ", " ##  "}},
        {',', {"     ", "     ", "     ", "     ", " ##  ", "  #  ", " #   "}},
        {':', {"     ", " ##  ", " ##  ", "     ", " ##  ", " ##  ", "     "}},
        {'/', {"    #", "    #", "   # ", "  #  ", " #   ", "#    ", "#    "}},
        {'+', {"     ", "  #  ", "  #  ", "#####", "  #  ", "  #  ", "     "}},
        {'=', {"     ", "     ", "#####", "     ", "#####", "     ", "     "}},
    };
    return font;
}

constexpr int GlyphWidth = 5, GlyphHeight = 7, Advance = 6;

}  // namespace

int TextWidth(const std::string& text, int scale) {
    return text.empty() ? 0 : (static_cast<int>(text.size()) * Advance - 1) * scale;
}

int DrawText(Image& image, const std::string& text, int x, int y, int scale, const Vec3& color) {
    for (size_t k = 0; k < text.size(); ++k) {
        const auto it =
            Font().find(static_cast<char>(std::toupper(static_cast<unsigned char>(text[k]))));
        if (it == Font().end()) continue;
        for (int row = 0; row < GlyphHeight; ++row)
            for (int col = 0; col < GlyphWidth; ++col) {
                if (it->second[row][col] != '#') continue;
                for (int dy = 0; dy < scale; ++dy)
                    for (int dx = 0; dx < scale; ++dx) {
                        const int px = x + (static_cast<int>(k) * Advance + col) * scale + dx;
                        const int py = y + row * scale + dy;
                        if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
                        float* p = &image.rgb[3 * (static_cast<size_t>(py) * image.width + px)];
                        p[0] = static_cast<float>(color.x);
                        p[1] = static_cast<float>(color.y);
                        p[2] = static_cast<float>(color.z);
                    }
            }
    }
    return TextWidth(text, scale);
}

Image ComposePanels(const std::vector<Panel>& panels, const Vec3& background, int gap, int scale) {
    int width = gap, height = 0;
    for (const Panel& p : panels) {
        width += p.image.width + gap;
        height = std::max(height, p.image.height);
    }
    const int captionHeight = (GlyphHeight + 4) * scale;
    Image out;
    out.width = width;
    out.height = gap + height + captionHeight + gap;
    out.rgb.resize(static_cast<size_t>(out.width) * out.height * 3);
    for (size_t i = 0; i < out.rgb.size(); i += 3) {
        out.rgb[i] = static_cast<float>(background.x);
        out.rgb[i + 1] = static_cast<float>(background.y);
        out.rgb[i + 2] = static_cast<float>(background.z);
    }
    int x = gap;
    for (const Panel& p : panels) {
        for (int row = 0; row < p.image.height; ++row)
            std::copy_n(&p.image.rgb[3 * static_cast<size_t>(row) * p.image.width],
                        3 * static_cast<size_t>(p.image.width),
                        &out.rgb[3 * (static_cast<size_t>(gap + row) * out.width + x)]);
        DrawText(out, p.caption, x + (p.image.width - TextWidth(p.caption, scale)) / 2,
                 gap + height + 2 * scale, scale, Vec3(0.05));
        x += p.image.width + gap;
    }
    return out;
}

}  // namespace blobtex
