// The std140, std430 and scalar rules (GLSL 4.60 section 7.6.2.2, VK_EXT_scalar_block_layout). The rules
// differ only in three roundings, so one class with a switch on the rule keeps them side by side.
#include "facet/compiler/layout/LayoutRules.h"

#include <algorithm>

namespace facet::compiler::layout {

using ast::ScalarKind;

namespace {
constexpr uint32_t kVec4Alignment = 16;  // std140's rounding of arrays and structs (a vec4 of floats)
}

const char* layoutRuleName(LayoutRule rule) {
    switch (rule) {
        case LayoutRule::Std140:
            return "std140";
        case LayoutRule::Std430:
            return "std430";
        case LayoutRule::Scalar:
            return "scalar";
    }
    return "?";
}

const LayoutRules& LayoutRules::std140() {
    static const LayoutRules rules(LayoutRule::Std140);
    return rules;
}
const LayoutRules& LayoutRules::std430() {
    static const LayoutRules rules(LayoutRule::Std430);
    return rules;
}
const LayoutRules& LayoutRules::scalar() {
    static const LayoutRules rules(LayoutRule::Scalar);
    return rules;
}
const LayoutRules& LayoutRules::of(LayoutRule rule) {
    switch (rule) {
        case LayoutRule::Std140:
            return std140();
        case LayoutRule::Std430:
            return std430();
        case LayoutRule::Scalar:
            return scalar();
    }
    return std140();
}

uint32_t LayoutRules::scalarSize(ScalarKind kind) {
    switch (kind) {
        case ScalarKind::Int8:
        case ScalarKind::UInt8:
            return 1;
        case ScalarKind::Int16:
        case ScalarKind::UInt16:
        case ScalarKind::Half:
            return 2;
        case ScalarKind::Double:
        case ScalarKind::Int64:
        case ScalarKind::UInt64:
            return 8;
        case ScalarKind::Bool:  // GLSL bool in a block is 32 bits; HLSL bool too
        case ScalarKind::Int:
        case ScalarKind::UInt:
        case ScalarKind::Float:
            return 4;
    }
    return 4;
}

SizeAlign LayoutRules::scalarLayout(ScalarKind kind) const {
    uint32_t s = scalarSize(kind);
    return {s, s};
}

SizeAlign LayoutRules::vectorLayout(ScalarKind kind, uint32_t components) const {
    uint32_t s = scalarSize(kind);
    if (components <= 1) return {s, s};
    if (m_rule == LayoutRule::Scalar) return {s * components, s};
    return {s * components, s * (components == 2 ? 2 : 4)};
}

uint32_t LayoutRules::arrayStride(SizeAlign element) const {
    uint32_t stride = alignUp(element.size, element.alignment);
    if (m_rule == LayoutRule::Std140) stride = alignUp(stride, kVec4Alignment);
    return stride;
}

uint32_t LayoutRules::arrayAlignment(SizeAlign element) const {
    return m_rule == LayoutRule::Std140 ? std::max(element.alignment, kVec4Alignment) : element.alignment;
}

uint32_t LayoutRules::structAlignment(uint32_t largestMemberAlignment) const {
    uint32_t a = std::max(largestMemberAlignment, 1u);
    return m_rule == LayoutRule::Std140 ? std::max(a, kVec4Alignment) : a;
}

MatrixShape LayoutRules::matrixLayout(ScalarKind kind, uint32_t rows, uint32_t cols, MatrixLayout layout) const {
    // A matrix is laid out exactly like an array of its stored vectors (GLSL rules 5 and 7).
    MatrixShape m;
    m.vectorCount = layout == MatrixLayout::RowMajor ? rows : cols;
    m.vectorSize = layout == MatrixLayout::RowMajor ? cols : rows;
    SizeAlign vec = vectorLayout(kind, m.vectorSize);
    m.stride = arrayStride(vec);
    m.sizeAlign = {m.stride * m.vectorCount, arrayAlignment(vec)};
    return m;
}

}  // namespace facet::compiler::layout
