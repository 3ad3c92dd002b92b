#include "BlockFiller.h"

#include <algorithm>
#include <cstring>
#include <vector>

#include "facet/compiler/sema/Type.h"

namespace facet::test {

namespace layout = compiler::layout;

float valueForPath(const std::string& path, uint32_t component) {
    uint32_t h = 2166136261u;  // FNV-1a
    for (char c : path) h = (h ^ uint8_t(c)) * 16777619u;
    h = (h ^ (component + 1)) * 16777619u;
    return 0.2f + 0.8f * float(h % 1000) / 999.0f;
}

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// One leaf's bytes: floats from the path (positions lifted above the surface so lights sit over it),
/// integers the fill count, bools true.
std::vector<uint8_t> leafBytes(const layout::UniformField& field, const FillValues& values) {
    const compiler::ast::Type* type = field.type;
    const uint32_t components = field.size / 4;
    std::vector<uint8_t> bytes(field.size);
    // A quad light's corners: a square above the plane, counter-clockwise seen from above (facing it).
    const size_t corner = field.path.find("vertices[");
    const int cornerIndex = corner == std::string::npos ? -1 : field.path[corner + 9] - '0';
    for (uint32_t c = 0; c < components; ++c) {
        uint32_t word;
        if (type && compiler::ast::isFloatScalar(type->scalar)) {
            float v = valueForPath(field.path, c);
            if (cornerIndex >= 0) {
                const float square[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
                v = c == 2 ? 1.5f : square[cornerIndex & 3][c];
            } else if (endsWith(field.path, "position")) {
                v = c == 2 ? 1.0f + v : 4.0f * v - 2.4f;  // lights above the plane, spread over it
            } else if (endsWith(field.path, "direction")) {
                v = c == 2 ? -1.0f : v - 0.6f;  // shining down onto the plane
            }
            std::memcpy(&word, &v, 4);
        } else if (type && type->scalar == compiler::ast::ScalarKind::Bool) {
            word = 1;
        } else {
            word = uint32_t(values.count);
        }
        std::memcpy(&bytes[c * 4], &word, 4);
    }
    return bytes;
}

}  // namespace

Status fillBlock(rhi::ParameterBlock& block, const layout::BlockBindingLayout& reflected, const FillValues& values) {
    for (const layout::UniformField& field : reflected.uniformFields) {
        if (field.kind != layout::LayoutKind::Scalar && field.kind != layout::LayoutKind::Vector) continue;
        std::vector<uint8_t> bytes = leafBytes(field, values);
        FACET_TRY(block.setUniformBytes(field.offset, bytes.data(), bytes.size()));
    }
    // Matrices: the identity, so a camera's viewProj leaves the geometry where the vertex stage put it.
    for (const layout::UniformField& field : reflected.uniformFields) {
        if (field.kind != layout::LayoutKind::Matrix) continue;
        const uint32_t vectors = field.matrixStride ? field.size / field.matrixStride : 0;
        for (uint32_t v = 0; v < vectors; ++v) {
            float column[4] = {0, 0, 0, 0};
            if (v < 4) column[v] = 1.0f;
            FACET_TRY(block.setUniformBytes(field.offset + v * field.matrixStride, column,
                                            std::min<uint32_t>(16, field.matrixStride)));
        }
    }
    for (uint32_t s = 0; s < reflected.slots.size(); ++s) {
        const layout::SlotLayout& slot = reflected.slots[s];
        for (uint32_t e = 0; e < slot.count; ++e) {
            switch (slot.kind) {
                case layout::SlotKind::SampledTexture: FACET_TRY(block.setTexture(s, values.texture, e)); break;
                case layout::SlotKind::Sampler: FACET_TRY(block.setSampler(s, values.sampler, e)); break;
                default:
                    return makeError("fillBlock: slot '" + slot.name + "' (" + layout::slotKindName(slot.kind) +
                                     ") is not a texture or sampler; this filler does not bind it");
            }
        }
    }
    return block.commit();
}

}  // namespace facet::test
