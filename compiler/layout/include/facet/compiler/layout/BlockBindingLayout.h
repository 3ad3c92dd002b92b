#pragma once
// The binding layout of one parameter block (docs/parameter-blocks.md): its std140 uniform data with the offset
// of every plain field by path, its resource slots with the Vulkan binding and GL index each takes, the GL
// combined (texture, sampler) pairs and the nested blocks. It is computed from the block's type alone, so it is
// known before any entry point is specialized. The structs mirror rhi::BlockLayoutDesc, SlotDesc and
// CombinedPair field for field (the compiler never includes rhi/: rhi converts them).
#include <string>
#include <vector>

#include "facet/compiler/layout/TypeLayout.h"

namespace facet::compiler::layout {

/// What a slot holds; the same values as rhi::SlotKind.
enum class SlotKind : uint8_t {
    SampledTexture,          // Texture1D/2D/3D/Cube(+Array)
    Sampler,                 // SamplerState / SamplerComparisonState
    CombinedTextureSampler,  // Sampler2D, SamplerCube, ...: texture and sampler in one binding
    UniformBuffer,           // nested ConstantBuffer<U>, or a cbuffer among loose parameters
    StorageBuffer,           // StructuredBuffer, RWStructuredBuffer, ByteAddressBuffer, RWByteAddressBuffer
    StorageImage,            // RWTexture*
    UniformTexelBuffer,      // Buffer<T> (GLSL samplerBuffer; GL: a texture unit)
    StorageTexelBuffer,      // RWBuffer<T> (GLSL imageBuffer; GL: an image unit)
};
const char* slotKindName(SlotKind kind);

/// The GL binding spaces; the same values as rhi::GlBindingClass.
enum class GlBindingClass : uint8_t { UniformBuffer, TextureUnit, StorageBuffer, ImageUnit, Count };
constexpr size_t kGlBindingClassCount = size_t(GlBindingClass::Count);

/// One node of the block's plain data, by path: "tint", "lights.head", "lights.head.lights[3].position".
/// Structs, arrays and their elements each have an entry, so a cursor finds any of them by name.
struct UniformField {
    std::string path;
    uint32_t offset = 0;  // from the start of the block's uniform data
    uint32_t size = 0;
    ast::Type* type = nullptr;
    LayoutKind kind = LayoutKind::Scalar;
    uint32_t arrayCount = 0;
    uint32_t arrayStride = 0;
    uint32_t matrixStride = 0;
    MatrixLayout matrixLayout = MatrixLayout::RowMajor;
};

/// One resource slot (rhi::SlotDesc): every resource field, depth first through nested structs and arrays of
/// structs; a `Texture2D tex` inside `S items[4]` is one slot "items.tex" with count 4 (elements in the
/// order of the flattened array indices, outermost first).
struct SlotLayout {
    std::string name;
    SlotKind kind = SlotKind::SampledTexture;
    uint32_t count = 1;
    TextureShape textureShape = TextureShape::None;  // texture and image slots
    bool writable = false;
    bool comparison = false;
    uint32_t vkBinding = 0;  // in the block's descriptor set: 1, 2, ... in slot order (0 is the uniform data)
    uint32_t glIndex = 0;    // first index in the block's range of the slot's GL class (unused for textures, samplers)
    /// The resource's layout: UniformBuffer: U's std140 layout in `element`; StorageBuffer: T's std430 layout.
    TypeLayout resource;
};

/// GL: one texture unit sampling a texture slot element with a sampler slot element (rhi::CombinedPair).
struct CombinedPair {
    static constexpr uint32_t kNoSampler = ~0u;
    uint32_t textureSlot = 0;
    uint32_t textureElement = 0;
    uint32_t samplerSlot = kNoSampler;
    uint32_t samplerElement = 0;
    uint32_t glUnit = 0;  // in the block's TextureUnit range
};

/// One (texture, sampler) combination the code uses, the input of the GL pairing. Another stage computes them
/// from the IR as the union over every function of the loaded modules, so they never depend on the entry point.
/// Paths are relative to `owner`, a struct type: a use applies to every place that type occurs in a block (each
/// element of an array of it too). Elements index the flattened resource array within one `owner` value.
struct TextureSamplerUse {
    const ast::Type* owner = nullptr;  // null: the program's loose parameters
    std::string texture;
    uint32_t textureElement = 0;
    std::string sampler;  // empty: the texture is only fetched (texelFetch), no sampler
    uint32_t samplerElement = 0;
};
using TextureSamplerUses = std::vector<TextureSamplerUse>;

struct BlockBindingLayout {
    std::string name;               // the element type's name ("TexturedLambertian"); "$Globals" for loose ones
    std::string pathInParent;       // a nested block: its field path in the parent block; empty otherwise
    ast::Type* type = nullptr;      // the element type T of ParameterBlock<T> (null for loose parameters)
    uint32_t uniformSize = 0;       // bytes of std140 data, rounded up to the struct's alignment; 0 = none
    uint32_t uniformVkBinding = 0;  // reserved even when there is no uniform data
    TypeLayout data;                // T's whole std140 layout
    std::vector<UniformField> uniformFields;
    std::vector<SlotLayout> slots;
    std::vector<CombinedPair> combinedPairs;
    uint32_t glRange[kGlBindingClassCount] = {};  // how many indices of each GL class the block occupies
    std::vector<BlockBindingLayout> children;     // nested ParameterBlock<U> fields, in declaration order

    const SlotLayout* findSlot(std::string_view slotName, uint32_t* index = nullptr) const;
    const UniformField* findField(std::string_view path) const;
    uint32_t glRangeSize(GlBindingClass c) const { return glRange[size_t(c)]; }
};

/// The layout of `ParameterBlock<T>` (or of T itself) for a concrete T. `uses` may hold uses of any types; those
/// whose owner occurs in T (T itself included) become its pairs.
Result<BlockBindingLayout> layoutParameterBlock(ast::Type* type, TypeLayoutBuilder& builder,
                                                const TextureSamplerUses& uses = {});

/// The layout of a block whose fields are given as an already computed std140 struct layout (the program's loose
/// parameters); `type` is what uses name as their owner at its root (null for loose parameters).
Result<BlockBindingLayout> layoutBlockFromData(std::string name, ast::Type* type, TypeLayout data,
                                               TypeLayoutBuilder& builder, const TextureSamplerUses& uses);

namespace detail {
/// Where a struct type occurs in a block: its path and how many values of it the path stands for.
struct Occurrence {
    const ast::Type* type = nullptr;
    std::string path;
    uint32_t instances = 1;
};
/// CombinedPairs.cpp: the block's pairs from the uses (validated, deduplicated, sorted) plus a pair without a
/// sampler for every texture element no use names; glUnit in that order.
Result<std::vector<CombinedPair>> combinePairs(const BlockBindingLayout& block, const std::vector<Occurrence>& where,
                                               const TextureSamplerUses& uses);
}  // namespace detail

}  // namespace facet::compiler::layout
