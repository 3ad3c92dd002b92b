#pragma once
// A checked cursor into a parameter block by field path (docs/block-cursor.md): `cursor["head"]["lights"][3]
// ["position"].setFloats(p, 3)` walks the block's reflected TypeLayout tree, and the write is checked against
// the reflected type of the node it reached. A cursor is a small value: navigation allocates nothing (the path is
// kept as a list of steps and spelt out only for path() and for error messages), so hot code may also resolve a
// cursor once at load and write through it every frame. A navigation error (an unknown field, an index out of
// range) is remembered by the cursor and returned by the next write, so a whole chain is one checked expression.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "facet/common/Result.h"
#include "facet/compiler/layout/BlockBindingLayout.h"
#include "facet/rhi/ParameterBlock.h"

namespace facet::rhi::reflect {

class BlockCursor {
public:
    /// How many field and index steps a path may take; a deeper path is an error of the cursor (not a crash).
    static constexpr uint32_t kMaxDepth = 16;

    /// An unbound cursor (for members filled in later): valid() is false and every write fails.
    BlockCursor() = default;
    /// A cursor at the root of `block`, whose layout was made from `layout` (toBlockLayoutDesc). Both must
    /// outlive the cursor.
    BlockCursor(ParameterBlock& block, const compiler::layout::BlockBindingLayout& layout);

    /// The field `name` of the struct under the cursor.
    BlockCursor operator[](std::string_view name) const;
    /// Element `index` of the array under the cursor.
    BlockCursor operator[](uint32_t index) const;
    /// Element `index` (int and size_t overloads, so `cursor[3]` and `cursor[i]` with a size_t both resolve; a
    /// negative index is an out-of-range error).
    BlockCursor operator[](int index) const;
    BlockCursor operator[](size_t index) const;

    /// The same path on another block made from the same reflected layout (resolve paths once, write many blocks
    /// of one type); an error cursor when the block's uniform size or slot count differs from the layout's.
    BlockCursor on(ParameterBlock& block) const;

    /// True when every step so far succeeded.
    bool valid() const { return m_error == nullptr && m_node != nullptr; }
    /// The navigation error, or success.
    Status status() const;
    /// "LightPair<...>.head.lights[3].position": the block's type name, then the steps taken.
    std::string path() const;
    /// Offset of the node's plain data from the start of the block's uniform data (0 when invalid).
    uint32_t offset() const { return m_offset; }
    /// The flattened element index a resource under the cursor takes in its slot (outermost array first).
    uint32_t element() const { return m_element; }
    /// The reflected layout node under the cursor (null when invalid).
    const compiler::layout::TypeLayout* node() const { return m_node; }

    // Scalar writes: the node must be a scalar of exactly that type (an enum takes int32_t; a bool is stored
    // as a 32-bit 0 or 1, as std140 does).
    Status set(float value) const;
    Status set(int32_t value) const;
    Status set(uint32_t value) const;
    Status set(bool value) const;
    /// Not provided: say 1.0f (a float field) explicitly, so a double never narrows silently.
    Status set(double value) const = delete;

    /// A float scalar (count 1), vector (count = its size), matrix (count rows*cols, given row-major as the
    /// shader's m[row][col]; each stored vector is written at the reflected matrix stride) or array of float
    /// scalars or vectors (count = elements * components, elements at the array stride).
    Status setFloats(const float* values, size_t count) const;
    /// The same for int scalars, vectors and arrays of them.
    Status setInts(const int32_t* values, size_t count) const;
    /// The same for uint scalars, vectors and arrays of them.
    Status setUInts(const uint32_t* values, size_t count) const;
    /// A whole node's plain data as laid out by reflection (a C++ mirror struct): size must equal the node's.
    Status setBytes(const void* data, size_t size) const;

    /// A texture field (at the cursor's element of its slot).
    Status setTexture(Ref<Texture> texture) const;
    /// A SamplerState / SamplerComparisonState field.
    Status setSampler(Ref<Sampler> sampler) const;
    /// A StructuredBuffer / ByteAddressBuffer field; size 0 binds from offset to the end.
    Status setStorageBuffer(Ref<Buffer> buffer, uint64_t offset = 0, uint64_t size = 0) const;
    /// A ConstantBuffer<U> field; size 0 binds from offset to the end.
    Status setUniformBuffer(Ref<Buffer> buffer, uint64_t offset = 0, uint64_t size = 0) const;
    /// An RWTexture field (element 0 only: the RHI binds one image per slot).
    Status setStorageImage(Ref<Texture> texture, uint32_t mipLevel = 0) const;

private:
    /// One step of the path: a field (the field's layout node) or an index into an array.
    struct Step {
        const compiler::layout::TypeLayout* field = nullptr;  // null: an index step
        uint32_t index = 0;
    };

    /// A copy that failed: the message follows the path (and `step`, the step that failed, when given).
    BlockCursor withError(std::string message, std::string_view step = {}) const;
    Status fail(std::string_view what) const;
    Status typeError(std::string_view expected, std::string_view given) const;
    Status writeComponents(const void* values, size_t count, int scalarKind, const char* given) const;
    Status resourceSlot(int expectedSlotKind, const char* given, uint32_t& slot) const;
    std::string expectedName() const;

    ParameterBlock* m_block = nullptr;
    const compiler::layout::BlockBindingLayout* m_layout = nullptr;
    const compiler::layout::TypeLayout* m_node = nullptr;
    uint32_t m_offset = 0;
    uint32_t m_element = 0;
    uint32_t m_depth = 0;
    Step m_steps[kMaxDepth];
    /// The first navigation error (path included), shared by the copies made from this cursor; null if none.
    std::shared_ptr<const std::string> m_error;
};

}  // namespace facet::rhi::reflect
