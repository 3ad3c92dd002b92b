#pragma once
// A minimal RGBA8 canvas for charts: filled rectangles, axis-aligned lines and stb_easy_font text.
#include <cstdint>
#include <string>

#include "facet/common/Image.h"

namespace facet::bench {

/// An RGB color; alpha is always opaque.
struct Color {
    uint8_t r, g, b;
};

/// Draws into an Image, clipping everything to its bounds.
class Canvas {
public:
    /// A width x height canvas filled with background.
    Canvas(uint32_t width, uint32_t height, Color background);

    /// Fills [x0, x1) x [y0, y1) (any order of corners; clipped).
    void fillRect(int x0, int y0, int x1, int y1, Color color);
    /// A 1-pixel horizontal line from x0 to x1 inclusive.
    void hline(int x0, int x1, int y, Color color);
    /// A 1-pixel vertical line from y0 to y1 inclusive.
    void vline(int x, int y0, int y1, Color color);
    /// Text with its top-left corner at (x, y), each font pixel drawn as scale x scale.
    void text(int x, int y, const std::string& text, int scale, Color color);

    /// Width in pixels of text at the given scale.
    static int textWidth(const std::string& text, int scale);
    /// Height in pixels of one line of text at the given scale.
    static int textHeight(int scale);

    /// The finished image.
    const Image& image() const { return m_image; }

private:
    Image m_image;
};

}  // namespace facet::bench
