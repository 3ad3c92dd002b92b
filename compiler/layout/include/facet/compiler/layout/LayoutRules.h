#pragma once
// The memory layout rules of the targets, in one place (docs/layout.md): std140 for uniform data, std430
// for storage buffers, and a scalar rule (VK_EXT_scalar_block_layout) kept for later. A rule says how big and how
// aligned a scalar, a vector, an array element and a struct are; TypeLayout.h walks types with it.
// docs/layout.md has the rules with examples.
#include <cstdint>

#include "facet/compiler/sema/Type.h"

namespace facet::compiler::layout {

enum class LayoutRule : uint8_t {
    Std140,  // uniform buffers: arrays and structs rounded to 16 bytes
    Std430,  // storage buffers: like std140 without the rounding to 16
    Scalar,  // everything aligned to its component (no vec3 padding); not used by a target yet
};
const char* layoutRuleName(LayoutRule rule);

/// How a matrix is stored. Facet's default is RowMajor: each row of `floatRxC` is one C-vector in memory, like
/// a C++ `float m[R][C]` (docs/layout.md says why).
enum class MatrixLayout : uint8_t { RowMajor, ColumnMajor };

struct SizeAlign {
    uint32_t size = 0;
    uint32_t alignment = 1;
};

/// A matrix stored as `vectorCount` vectors of `vectorSize` components, `stride` bytes apart.
struct MatrixShape {
    uint32_t vectorCount = 0;  // rows when row-major, columns when column-major
    uint32_t vectorSize = 0;   // components of each stored vector
    uint32_t stride = 0;       // the matrix stride: bytes between consecutive stored vectors
    SizeAlign sizeAlign;
};

/// One layout rule. Stateless; the three rules are static objects.
class LayoutRules {
public:
    static const LayoutRules& std140();
    static const LayoutRules& std430();
    static const LayoutRules& scalar();
    static const LayoutRules& of(LayoutRule rule);

    LayoutRule rule() const { return m_rule; }
    const char* name() const { return layoutRuleName(m_rule); }

    /// bool, int and uint are 4 bytes (bool is stored as a 32-bit value on both APIs), half 2, double and the
    /// 64-bit integers 8; a scalar is aligned to its size.
    static uint32_t scalarSize(ast::ScalarKind kind);
    SizeAlign scalarLayout(ast::ScalarKind kind) const;
    /// N components: size N * s; alignment 2s for N = 2 and 4s for N = 3 or 4 (a vec3 is aligned like a vec4
    /// but only 12 bytes long, so a float may follow it in the same 16 bytes). Scalar rule: aligned to s.
    SizeAlign vectorLayout(ast::ScalarKind kind, uint32_t components) const;
    /// The distance between array elements of an element with this size and alignment: the size rounded up to
    /// the alignment, and in std140 further up to 16 (a `float a[4]` has stride 16).
    uint32_t arrayStride(SizeAlign element) const;
    /// An array's alignment: the element's; std140 rounds it up to 16.
    uint32_t arrayAlignment(SizeAlign element) const;
    /// A struct's alignment from its largest member alignment; std140 rounds it up to 16. The struct's size is
    /// its members' end rounded up to this alignment, so a member after a struct starts at such a multiple.
    uint32_t structAlignment(uint32_t largestMemberAlignment) const;
    /// `rows x cols` matrix of `kind` stored as `layout` says: an array of its stored vectors.
    MatrixShape matrixLayout(ast::ScalarKind kind, uint32_t rows, uint32_t cols, MatrixLayout layout) const;

private:
    explicit LayoutRules(LayoutRule rule) : m_rule(rule) {}
    LayoutRule m_rule;
};

/// `value` rounded up to a multiple of `alignment` (a power of two or any positive number).
inline uint32_t alignUp(uint32_t value, uint32_t alignment) {
    return alignment <= 1 ? value : (value + alignment - 1) / alignment * alignment;
}

}  // namespace facet::compiler::layout
