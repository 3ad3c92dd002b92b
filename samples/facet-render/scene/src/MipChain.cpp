// The 2x2 box filter of MipChain.h, with exact sRGB decoding (a 256-entry table) and encoding.
#include "facet/render/MipChain.h"

#include <array>
#include <cmath>

namespace facet::render {

namespace {

float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }
float linearToSrgb(float c) { return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f; }

const std::array<float, 256>& srgbDecodeTable() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) t[size_t(i)] = srgbToLinear(float(i) / 255.0f);
        return t;
    }();
    return table;
}

uint8_t toByte(float v) { return uint8_t(std::lround(std::fmin(std::fmax(v, 0.0f), 1.0f) * 255.0f)); }

/// The level below a width x height level of RGBA8 texels.
MipLevel halve(uint32_t width, uint32_t height, const std::vector<uint8_t>& source, bool srgb) {
    MipLevel dst;
    dst.width = width > 1 ? width / 2 : 1;
    dst.height = height > 1 ? height / 2 : 1;
    dst.rgba8.resize(size_t(dst.width) * dst.height * 4);
    const std::array<float, 256>& decode = srgbDecodeTable();
    for (uint32_t y = 0; y < dst.height; ++y)
        for (uint32_t x = 0; x < dst.width; ++x) {
            // A dimension already at 1 is averaged with itself.
            const uint32_t x0 = width > 1 ? 2 * x : 0, x1 = width > 1 ? 2 * x + 1 : 0;
            const uint32_t y0 = height > 1 ? 2 * y : 0, y1 = height > 1 ? 2 * y + 1 : 0;
            const uint8_t* texels[4] = {&source[(size_t(y0) * width + x0) * 4],
                                        &source[(size_t(y0) * width + x1) * 4],
                                        &source[(size_t(y1) * width + x0) * 4],
                                        &source[(size_t(y1) * width + x1) * 4]};
            uint8_t* out = &dst.rgba8[(size_t(y) * dst.width + x) * 4];
            for (int c = 0; c < 4; ++c) {
                const bool colour = srgb && c < 3;  // alpha is always linear
                float sum = 0.0f;
                for (const uint8_t* t : texels) sum += colour ? decode[t[c]] : float(t[c]) / 255.0f;
                const float mean = sum / 4.0f;
                out[c] = toByte(colour ? linearToSrgb(mean) : mean);
            }
        }
    return dst;
}

}  // namespace

uint32_t mipLevelCount(uint32_t width, uint32_t height) {
    uint32_t levels = 1;
    for (uint32_t size = width > height ? width : height; size > 1; size /= 2) ++levels;
    return levels;
}

std::vector<MipLevel> buildMipChain(const ImageData& image) {
    std::vector<MipLevel> chain;
    const uint32_t levels = mipLevelCount(image.width, image.height);
    if (levels <= 1 || image.rgba8.size() != size_t(image.width) * image.height * 4) return chain;
    chain.reserve(levels - 1);
    chain.push_back(halve(image.width, image.height, image.rgba8, image.srgb));  // from the image, not a copy
    while (chain.size() + 1 < levels) {
        const MipLevel& above = chain.back();
        chain.push_back(halve(above.width, above.height, above.rgba8, image.srgb));
    }
    return chain;
}

}  // namespace facet::render
