#include "blobtex/io/legend.h"

#include <algorithm>
#include <cmath>
#include <cstring>

// stb's font is a handful of static functions in a header; not every one is called here.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

namespace blobtex {

namespace {

// Layout in font units (stb's glyphs are about 7 high); scaled up on wide images.
int Scale(int width) { return width >= 480 ? 2 : 1; }
constexpr int LineHeight = 12, Pad = 4, Swatch = 8, ColumnGap = 14;

int TextWidth(const std::string& text) {
    std::vector<char> buf(text.begin(), text.end());
    buf.push_back('\0');
    return stb_easy_font_width(buf.data());
}

struct Layout {
    std::vector<std::string> caption;     // its lines, wrapped at words to the width
    std::vector<std::pair<int, int>> at;  // each shown entry's (x, y), font units
    std::string more;                     // how many were left out, if any
    int lines = 0;
};

std::vector<std::string> Wrap(const std::string& text, int units) {
    std::vector<std::string> lines;
    std::string line, word;
    const auto flushWord = [&] {
        if (word.empty()) return;
        const std::string joined = line.empty() ? word : line + " " + word;
        if (!line.empty() && TextWidth(joined) > units) {
            lines.push_back(line);
            line = word;
        } else {
            line = joined;
        }
        word.clear();
    };
    for (char c : text) {
        if (c == ' ') {
            flushWord();
        } else {
            word += c;
        }
    }
    flushWord();
    if (!line.empty()) lines.push_back(line);
    return lines;
}

// Entries flow left to right in columns of equal width, as many as fit.
Layout Place(int width, const std::string& caption, const std::vector<LegendEntry>& entries,
             std::vector<LegendEntry>& shown) {
    shown.assign(entries.begin(), entries.begin() + std::min(entries.size(), MaxLegendEntries));
    Layout l;
    const int units = width / Scale(width);
    int widest = 0;
    for (const LegendEntry& e : shown) widest = std::max(widest, TextWidth(e.label));
    const int column = Swatch + 4 + widest + ColumnGap;
    const int perRow = std::max(1, (units - 2 * Pad) / std::max(1, column));
    l.caption = Wrap(caption, units - 2 * Pad);
    l.lines = static_cast<int>(l.caption.size());
    for (size_t i = 0; i < shown.size(); ++i) {
        const int row = static_cast<int>(i) / perRow, col = static_cast<int>(i) % perRow;
        l.at.emplace_back(Pad + col * column, Pad + (l.lines + row) * LineHeight);
    }
    if (!shown.empty()) l.lines += (static_cast<int>(shown.size()) + perRow - 1) / perRow;
    if (entries.size() > MaxLegendEntries) {  // a line of its own, after the columns
        l.more = "... and " + std::to_string(entries.size() - MaxLegendEntries) + " more";
        ++l.lines;
    }
    return l;
}

void Fill(int width, int top, std::vector<float>& rgb, int height, double x0, double y0, double x1,
          double y1, const Vec3& c) {
    const int s = Scale(width);
    const int ix0 = std::max(0, static_cast<int>(std::floor(x0 * s))),
              ix1 = std::min(width, static_cast<int>(std::ceil(x1 * s)));
    const int iy0 = std::max(0, static_cast<int>(std::floor(y0 * s))) + top,
              iy1 = std::min(height, static_cast<int>(std::ceil(y1 * s)) + top);
    for (int y = iy0; y < iy1; ++y)
        for (int x = ix0; x < ix1; ++x)
            for (int k = 0; k < 3; ++k)
                rgb[3 * (static_cast<size_t>(y) * width + x) + k] = static_cast<float>(c[k]);
}

void Text(int width, int top, std::vector<float>& rgb, int height, int x, int y,
          const std::string& text) {
    std::vector<char> buf(text.begin(), text.end());
    buf.push_back('\0');
    std::vector<char> quads(static_cast<size_t>(std::max<size_t>(1, text.size())) * 270 * 4);
    const int n = stb_easy_font_print(static_cast<float>(x), static_cast<float>(y), buf.data(),
                                      nullptr, quads.data(), static_cast<int>(quads.size()));
    // Each quad is four vertices of (x, y, z: float; colour: 4 bytes), axis-aligned.
    for (int q = 0; q < n; ++q) {
        float v[16];
        std::memcpy(v, quads.data() + static_cast<size_t>(q) * 64, sizeof v);
        Fill(width, top, rgb, height, v[0], v[1], v[8], v[9], Vec3(0.9));
    }
}

}  // namespace

int LegendHeight(int width, const std::string& caption, const std::vector<LegendEntry>& entries) {
    if (caption.empty() && entries.empty()) return 0;
    std::vector<LegendEntry> shown;
    const Layout l = Place(width, caption, entries, shown);
    return Scale(width) * (2 * Pad + l.lines * LineHeight);
}

void AppendLegend(int width, int& height, std::vector<float>& rgb, const std::string& caption,
                  const std::vector<LegendEntry>& entries) {
    const int strip = LegendHeight(width, caption, entries);
    if (strip == 0) return;
    std::vector<LegendEntry> shown;
    const Layout l = Place(width, caption, entries, shown);
    const int top = height;
    height += strip;
    rgb.resize(static_cast<size_t>(width) * height * 3, 0.02f);  // a dark strip
    for (size_t i = 0; i < l.caption.size(); ++i)
        Text(width, top, rgb, height, Pad, Pad + static_cast<int>(i) * LineHeight, l.caption[i]);
    for (size_t i = 0; i < shown.size(); ++i) {
        const auto [x, y] = l.at[i];
        Fill(width, top, rgb, height, x, y, x + Swatch, y + Swatch, shown[i].color);
        Text(width, top, rgb, height, x + Swatch + 4, y + 1, shown[i].label);
    }
    if (!l.more.empty())
        Text(width, top, rgb, height, Pad, Pad + (l.lines - 1) * LineHeight, l.more);
}

}  // namespace blobtex
