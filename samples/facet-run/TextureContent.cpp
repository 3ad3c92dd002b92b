#include "TextureContent.h"

#include <cstring>

namespace facet::run {

namespace {

uint16_t floatToHalf(float value) {
    // Exact for the values made here (k / 255, in [0, 1]): round to nearest even on the 10-bit mantissa.
    uint32_t bits;
    std::memcpy(&bits, &value, 4);
    const uint32_t sign = (bits >> 16) & 0x8000u;
    const int exponent = int((bits >> 23) & 0xFF) - 127 + 15;
    uint32_t mantissa = bits & 0x7FFFFFu;
    if (exponent <= 0) {  // subnormal half (or zero)
        if (exponent < -10) return uint16_t(sign);
        mantissa |= 0x800000u;
        const uint32_t shift = uint32_t(14 - exponent);
        uint32_t half = mantissa >> shift;
        const uint32_t rest = mantissa & ((1u << shift) - 1);
        const uint32_t halfway = 1u << (shift - 1);
        if (rest > halfway || (rest == halfway && (half & 1))) ++half;
        return uint16_t(sign | half);
    }
    uint32_t half = (uint32_t(exponent) << 10) | (mantissa >> 13);
    const uint32_t rest = mantissa & 0x1FFFu;
    if (rest > 0x1000u || (rest == 0x1000u && (half & 1))) ++half;
    return uint16_t(sign | half);
}

}  // namespace

uint32_t mipLevelCount(const TextureInput& texture) {
    uint32_t maxLevels = 1;
    while ((texture.size >> maxLevels) > 0) ++maxLevels;
    if (texture.mipMaps == 0 || texture.mipMaps > maxLevels) return maxLevels;
    return texture.mipMaps;
}

uint32_t contentTexel(TextureContent content, int x, int y, int z, int size) {
    switch (content) {
        case TextureContent::Zero:
            return 0;
        case TextureContent::One:
            return 0xFFFFFFFFu;
        case TextureContent::Gradient: {
            // Slang divides by (size - 1) in float and truncates to a byte; a 1-texel level has only x = 0.
            auto channel = [size](int v) -> uint32_t {
                return size > 1 ? uint32_t(static_cast<unsigned char>(float(v) / float(size - 1) * 255.0f)) : 0u;
            };
            return 0xFF000000u + channel(x) + (channel(y) << 8) + (channel(z) << 16);
        }
        case TextureContent::ChessBoard: {
            const unsigned xSig = x < (size >> 1) ? 1 : 0;
            const unsigned ySig = y < (size >> 1) ? 1 : 0;
            const unsigned zSig = z < (size >> 1) ? 1 : 0;
            return (xSig ^ ySig ^ zSig) ? 0xFFFFFFFFu : 0xFF808080u;
        }
    }
    return 0;
}

Result<std::vector<TextureImage>> makeTextureImages(const TextureInput& texture, rhi::Format format,
                                                    uint32_t mipLevels) {
    if (format == rhi::Format::R32Uint && texture.content != TextureContent::Zero &&
        texture.content != TextureContent::One)
        return makeError("an R32_UINT texture takes content=zero or content=one only");
    const uint32_t layers = (texture.arrayLength ? texture.arrayLength : 1) * (texture.cube ? 6 : 1);
    std::vector<TextureImage> images;
    for (uint32_t layer = 0; layer < layers; ++layer) {
        for (uint32_t mip = 0; mip < mipLevels; ++mip) {
            const int size = int(texture.size >> mip);
            const int height = texture.dimension >= 2 ? size : 1;
            const int depth = texture.dimension == 3 ? size : 1;
            TextureImage image;
            image.layer = layer;
            image.mip = mip;
            image.bytes.reserve(size_t(size) * height * depth * rhi::formatTexelSize(format));
            auto put = [&image](const void* data, size_t n) {
                const uint8_t* bytes = static_cast<const uint8_t*>(data);
                image.bytes.insert(image.bytes.end(), bytes, bytes + n);
            };
            for (int z = 0; z < depth; ++z)
                for (int y = 0; y < height; ++y)
                    for (int x = 0; x < size; ++x) {
                        const uint32_t rgba = contentTexel(texture.content, x, y, z, size);
                        uint8_t channels[4] = {uint8_t(rgba), uint8_t(rgba >> 8), uint8_t(rgba >> 16),
                                               uint8_t(rgba >> 24)};
                        switch (format) {
                            case rhi::Format::RGBA8Unorm:
                            case rhi::Format::RGBA8Srgb:
                                put(channels, 4);
                                break;
                            case rhi::Format::R32Uint: {
                                const uint32_t value = texture.content == TextureContent::One ? 1u : 0u;
                                put(&value, 4);
                                break;
                            }
                            case rhi::Format::R32Float:
                            case rhi::Format::Depth32Float:
                            case rhi::Format::RGBA32Float: {
                                const int n = format == rhi::Format::RGBA32Float ? 4 : 1;
                                for (int c = 0; c < n; ++c) {
                                    const float value = float(channels[c]) * (1.0f / 255);
                                    put(&value, 4);
                                }
                                break;
                            }
                            case rhi::Format::RGBA16Float:
                                for (int c = 0; c < 4; ++c) {
                                    const uint16_t value = floatToHalf(float(channels[c]) * (1.0f / 255));
                                    put(&value, 2);
                                }
                                break;
                            default:
                                return makeError("facet-run makes no texture content of format " +
                                                 std::string(rhi::formatName(format)));
                        }
                    }
            images.push_back(std::move(image));
        }
    }
    return images;
}

rhi::Format formatFromSlangName(const std::string& name) {
    if (name.empty() || name == "R8G8B8A8_UNORM" || name == "RGBA_Unorm_UInt8") return rhi::Format::RGBA8Unorm;
    if (name == "R8G8B8A8_UNORM_SRGB") return rhi::Format::RGBA8Srgb;
    if (name == "R32_FLOAT" || name == "R_Float32" || name == "R32Float") return rhi::Format::R32Float;
    if (name == "R32G32B32A32_FLOAT" || name == "RGBA32Float" || name == "RGBA_Float32") return rhi::Format::RGBA32Float;
    if (name == "R16G16B16A16_FLOAT") return rhi::Format::RGBA16Float;
    if (name == "R32_UINT" || name == "R_UInt32" || name == "R32Uint") return rhi::Format::R32Uint;
    if (name == "D32_FLOAT") return rhi::Format::Depth32Float;
    return rhi::Format::Undefined;
}

}  // namespace facet::run
