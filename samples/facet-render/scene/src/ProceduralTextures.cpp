// Procedural textures. Values are computed per texel from its center so every size is consistent.
#include "ProceduralTextures.h"

#include <algorithm>
#include <cmath>

namespace facet::render {

namespace {

uint8_t toByte(float x) { return uint8_t(std::clamp(x, 0.0f, 1.0f) * 255.0f + 0.5f); }

// Linear to sRGB encoding, so colors given in linear space look the same after the sampler decodes them.
float encodeSrgb(float x) {
    x = std::clamp(x, 0.0f, 1.0f);
    return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

template <class F>
ImageData makeImage(const char* name, uint32_t size, bool srgb, F texel) {
    ImageData image;
    image.name = name;
    image.width = image.height = size;
    image.srgb = srgb;
    image.rgba8.resize(size_t(size) * size * 4);
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            glm::vec4 c = texel((float(x) + 0.5f) / float(size), (float(y) + 0.5f) / float(size));
            uint8_t* p = &image.rgba8[(size_t(y) * size + x) * 4];
            for (int k = 0; k < 4; ++k) p[k] = toByte(srgb && k < 3 ? encodeSrgb(c[k]) : c[k]);
        }
    return image;
}

}  // namespace

ImageData makeCheckerTexture(uint32_t size, const glm::vec3& colorA, const glm::vec3& colorB) {
    return makeImage("checker", size, true, [&](float u, float v) {
        bool odd = ((int(u * 8.0f) + int(v * 8.0f)) & 1) != 0;
        return glm::vec4(odd ? colorB : colorA, 1.0f);
    });
}

ImageData makeBumpNormalTexture(uint32_t size) {
    return makeImage("bumps", size, false, [](float u, float v) {
        // Dome of radius 0.4 cell centered in each of 4x4 cells; the height's gradient tilts the normal.
        float cu = (u * 4.0f - std::floor(u * 4.0f)) - 0.5f, cv = (v * 4.0f - std::floor(v * 4.0f)) - 0.5f;
        float r2 = cu * cu + cv * cv, kR = 0.4f;
        glm::vec3 n(0, 0, 1);
        if (r2 < kR * kR) {
            float h = std::sqrt(kR * kR - r2);
            n = glm::normalize(glm::vec3(cu, cv, h * 1.5f));
        }
        return glm::vec4(n * 0.5f + 0.5f, 1.0f);
    });
}

ImageData makeMetallicRoughnessTexture(uint32_t size) {
    return makeImage("metallic-roughness", size, false, [](float u, float v) {
        float metallic = (int(v * 4.0f) & 1) ? 1.0f : 0.0f;
        float roughness = 0.15f + 0.8f * u;
        return glm::vec4(1.0f, roughness, metallic, 1.0f);
    });
}

ImageData makeEmissiveTexture(uint32_t size) {
    return makeImage("emissive-grid", size, true, [](float u, float v) {
        float fu = u * 4.0f - std::floor(u * 4.0f), fv = v * 4.0f - std::floor(v * 4.0f);
        bool line = fu < 0.12f || fv < 0.12f;
        return line ? glm::vec4(1.0f, 0.6f, 0.2f, 1.0f) : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    });
}

ImageData makeOcclusionTexture(uint32_t size) {
    return makeImage("occlusion", size, false, [](float u, float v) {
        float fu = u * 2.0f - std::floor(u * 2.0f), fv = v * 2.0f - std::floor(v * 2.0f);
        float edge = std::min(std::min(fu, 1.0f - fu), std::min(fv, 1.0f - fv));  // 0 at edges, 0.5 center
        float ao = 0.35f + 0.65f * std::clamp(edge * 4.0f, 0.0f, 1.0f);
        return glm::vec4(ao, ao, ao, 1.0f);
    });
}

ImageData makeCutoutTexture(uint32_t size) {
    return makeImage("cutout-holes", size, true, [](float u, float v) {
        float fu = u * 4.0f - std::floor(u * 4.0f) - 0.5f, fv = v * 4.0f - std::floor(v * 4.0f) - 0.5f;
        bool hole = fu * fu + fv * fv < 0.3f * 0.3f;
        return glm::vec4(0.55f, 0.8f, 0.45f, hole ? 0.0f : 1.0f);
    });
}

}  // namespace facet::render
