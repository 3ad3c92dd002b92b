#pragma once
// RGBA8 images in memory, PNG files, and the tolerance comparison that image tests and the demo share.
#include <cstdint>
#include <string>
#include <vector>

#include "facet/common/Result.h"

namespace facet {

/// A tightly packed RGBA8 image; row 0 is the first row in memory (and the top row of a PNG).
struct Image {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> pixels;  // width * height * 4 bytes

    const uint8_t* pixel(uint32_t x, uint32_t y) const { return &pixels[(size_t(y) * width + x) * 4]; }
};

Status writePng(const std::string& path, const Image& image);
Result<Image> readPng(const std::string& path);

/// Tolerance for comparing two renderings: a pixel "differs" when any channel differs by more than
/// maxChannelDifference; the comparison passes when at most maxDifferingShare of the pixels differ.
struct ImageTolerance {
    int maxChannelDifference = 1;
    double maxDifferingShare = 0.001;
};

struct ImageComparison {
    bool sizesMatch = false;
    int largestChannelDifference = 0;
    size_t differingPixels = 0;
    size_t totalPixels = 0;
    Image difference;  // red where a pixel differs beyond tolerance, grey scale of the difference elsewhere

    bool passes(const ImageTolerance& tolerance) const;
    std::string summary() const;
};

ImageComparison compareImages(const Image& a, const Image& b, const ImageTolerance& tolerance);

}  // namespace facet
