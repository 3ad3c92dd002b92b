#include "facet/common/Image.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace facet {

Status writePng(const std::string& path, const Image& image) {
    if (image.pixels.size() != size_t(image.width) * image.height * 4 || image.width == 0)
        return makeError("writePng: image size does not match its pixel data (" + path + ")");
    if (!stbi_write_png(path.c_str(), int(image.width), int(image.height), 4, image.pixels.data(),
                        int(image.width * 4)))
        return makeError("writePng: cannot write " + path);
    return {};
}

Result<Image> readPng(const std::string& path) {
    int w = 0, h = 0, channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
    if (!data) return makeError("readPng: cannot read " + path + ": " + stbi_failure_reason());
    Image image{uint32_t(w), uint32_t(h), std::vector<uint8_t>(data, data + size_t(w) * h * 4)};
    stbi_image_free(data);
    return image;
}

bool ImageComparison::passes(const ImageTolerance& tolerance) const {
    if (!sizesMatch) return false;
    return double(differingPixels) <= tolerance.maxDifferingShare * double(totalPixels);
}

std::string ImageComparison::summary() const {
    std::ostringstream out;
    if (!sizesMatch) return "image sizes differ";
    out << differingPixels << " of " << totalPixels << " pixels differ beyond tolerance ("
        << (totalPixels ? 100.0 * double(differingPixels) / double(totalPixels) : 0.0)
        << "%), largest channel difference " << largestChannelDifference;
    return out.str();
}

ImageComparison compareImages(const Image& a, const Image& b, const ImageTolerance& tolerance) {
    ImageComparison result;
    result.sizesMatch = a.width == b.width && a.height == b.height && a.pixels.size() == b.pixels.size();
    if (!result.sizesMatch) return result;
    result.totalPixels = size_t(a.width) * a.height;
    result.difference = Image{a.width, a.height, std::vector<uint8_t>(a.pixels.size())};
    for (size_t i = 0; i < result.totalPixels; ++i) {
        int largest = 0;
        for (int c = 0; c < 4; ++c)
            largest = std::max(largest, std::abs(int(a.pixels[i * 4 + c]) - int(b.pixels[i * 4 + c])));
        result.largestChannelDifference = std::max(result.largestChannelDifference, largest);
        uint8_t* out = &result.difference.pixels[i * 4];
        if (largest > tolerance.maxChannelDifference) {
            ++result.differingPixels;
            out[0] = 255, out[1] = 0, out[2] = 0;
        } else {
            uint8_t grey = uint8_t(std::min(255, largest * 64));
            out[0] = out[1] = out[2] = grey;
        }
        out[3] = 255;
    }
    return result;
}

}  // namespace facet
