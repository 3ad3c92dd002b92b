// Canvas drawing. stb_easy_font emits quads of unit font pixels; each becomes a filled rectangle.
#include "Raster.h"

#include <algorithm>
#include <cstring>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"  // the header's static helpers we do not call
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

namespace facet::bench {

Canvas::Canvas(uint32_t width, uint32_t height, Color background) {
    m_image.width = width;
    m_image.height = height;
    m_image.pixels.resize(size_t(width) * height * 4);
    for (size_t i = 0; i < size_t(width) * height; ++i) {
        uint8_t* p = &m_image.pixels[i * 4];
        p[0] = background.r, p[1] = background.g, p[2] = background.b, p[3] = 255;
    }
}

void Canvas::fillRect(int x0, int y0, int x1, int y1, Color color) {
    if (x0 > x1) std::swap(x0, x1);
    if (y0 > y1) std::swap(y0, y1);
    x0 = std::max(x0, 0), y0 = std::max(y0, 0);
    x1 = std::min(x1, int(m_image.width)), y1 = std::min(y1, int(m_image.height));
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            uint8_t* p = &m_image.pixels[(size_t(y) * m_image.width + size_t(x)) * 4];
            p[0] = color.r, p[1] = color.g, p[2] = color.b, p[3] = 255;
        }
}

void Canvas::hline(int x0, int x1, int y, Color color) { fillRect(std::min(x0, x1), y, std::max(x0, x1) + 1, y + 1, color); }

void Canvas::vline(int x, int y0, int y1, Color color) { fillRect(x, std::min(y0, y1), x + 1, std::max(y0, y1) + 1, color); }

void Canvas::text(int x, int y, const std::string& text, int scale, Color color) {
    if (text.empty()) return;
    std::vector<char> chars(text.begin(), text.end());
    chars.push_back('\0');
    // About 270 bytes per character (the header's estimate); twice that leaves room for dense glyphs.
    std::vector<char> quads(chars.size() * 600);
    int count = stb_easy_font_print(0.0f, 0.0f, chars.data(), nullptr, quads.data(), int(quads.size()));
    for (int q = 0; q < count; ++q) {
        float corner[4][2];
        for (int v = 0; v < 4; ++v) std::memcpy(corner[v], quads.data() + (q * 4 + v) * 16, sizeof(float) * 2);
        float minX = std::min({corner[0][0], corner[1][0], corner[2][0], corner[3][0]});
        float maxX = std::max({corner[0][0], corner[1][0], corner[2][0], corner[3][0]});
        float minY = std::min({corner[0][1], corner[1][1], corner[2][1], corner[3][1]});
        float maxY = std::max({corner[0][1], corner[1][1], corner[2][1], corner[3][1]});
        fillRect(x + int(minX * scale), y + int(minY * scale), x + int(maxX * scale), y + int(maxY * scale), color);
    }
}

int Canvas::textWidth(const std::string& text, int scale) {
    std::vector<char> chars(text.begin(), text.end());
    chars.push_back('\0');
    return stb_easy_font_width(chars.data()) * scale;
}

int Canvas::textHeight(int scale) { return 7 * scale; }  // cap height of stb_easy_font's glyphs

}  // namespace facet::bench
