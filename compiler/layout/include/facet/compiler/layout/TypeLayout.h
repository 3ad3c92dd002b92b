#pragma once
// The layout of a concrete type under one rule: a tree with a node per field, array element type and resource
// element, each with its offset, size and alignment. Resources (textures, samplers, buffers, nested blocks) take
// no bytes: they are bindings, listed by BlockBindingLayout. A type's layout depends only on the type, the rule
// and the default matrix layout, never on who uses it.
#include <string>
#include <vector>

#include "facet/common/Result.h"
#include "facet/compiler/layout/LayoutRules.h"
#include "facet/compiler/sema/SemanticChecker.h"

namespace facet::compiler::layout {

/// What a layout node is.
enum class LayoutKind : uint8_t {
    Scalar,
    Vector,
    Matrix,
    Array,
    Struct,
    Resource,        // texture, sampler, structured or byte-address buffer, storage image: a binding
    ConstantBuffer,  // ConstantBuffer<U>: a uniform-buffer binding of its own, U laid out std140
    ParameterBlock,  // ParameterBlock<U>: a block of its own (a Vulkan set, a GL range)
};
const char* layoutKindName(LayoutKind kind);

/// The binding class of a Resource node (and of the resource inside arrays of it).
enum class ResourceClass : uint8_t { None, SampledTexture, Sampler, StorageBuffer, StorageImage, CombinedTextureSampler,
                                     TexelBuffer /* Buffer<T>, RWBuffer<T> */ };

/// The shape of a texture or storage image.
enum class TextureShape : uint8_t {
    None,
    Texture1D,
    Texture1DArray,
    Texture2D,
    Texture2DArray,
    Texture3D,
    TextureCube,
    TextureCubeArray
};
const char* textureShapeName(TextureShape shape);

struct TypeLayout {
    std::string name;  // the field's name; empty for a root and for array elements
    ast::Type* type = nullptr;
    LayoutKind kind = LayoutKind::Scalar;
    uint32_t offset = 0;     // from the start of the enclosing struct (0 for a root, an element, a resource)
    uint32_t size = 0;       // bytes of plain data, padding inside included (arrays: count * stride)
    uint32_t alignment = 1;  // 1 for a node without plain data, so it moves nothing
    // Arrays: element count (0 = unsized, a runtime array) and stride.
    uint32_t arrayCount = 0;
    uint32_t arrayStride = 0;
    bool unsized = false;
    // Matrices: the distance between stored vectors, and which vectors are stored.
    uint32_t matrixStride = 0;
    MatrixLayout matrixLayout = MatrixLayout::RowMajor;
    // Resources.
    ResourceClass resourceClass = ResourceClass::None;
    TextureShape textureShape = TextureShape::None;
    bool writable = false;      // RW* resources
    bool comparison = false;    // SamplerComparisonState
    bool hasData = false;       // holds bytes of plain data (a struct of resources only holds none)
    bool hasResources = false;  // holds a binding somewhere inside (resources, buffers, nested blocks)
    /// Struct: its fields in declaration order (resources included, with size 0).
    std::vector<TypeLayout> fields;
    /// Array: the element's layout. ConstantBuffer/ParameterBlock: U's layout under std140. Structured buffers:
    /// the element's layout under std430. Zero or one entry.
    std::vector<TypeLayout> element;

    const TypeLayout* findField(std::string_view fieldName) const;
};

/// Choices a layout depends on besides the type and the rule (fixed per compilation, so layouts stay a
/// function of the type).
struct LayoutOptions {
    MatrixLayout defaultMatrixLayout = MatrixLayout::RowMajor;
};

/// Lays out concrete types. Cheap to make; holds no state besides its inputs.
class TypeLayoutBuilder {
public:
    explicit TypeLayoutBuilder(SemanticChecker& checker, LayoutOptions options = {})
        : m_checker(checker), m_options(options) {}

    /// The layout of `type` under `rules`; an error naming the type when it is not concrete (a generic
    /// parameter, an associated type of one, a symbolic size) or cannot be laid out (an interface, void).
    Result<TypeLayout> layoutOf(ast::Type* type, const LayoutRules& rules);
    /// The layout of an anonymous struct with these fields (a cbuffer's members, a program's loose globals).
    Result<TypeLayout> layoutOfFields(const std::vector<FieldInfo>& fields, const LayoutRules& rules,
                                      std::string name = {});
    SemanticChecker& checker() { return m_checker; }

private:
    Result<TypeLayout> layoutNode(ast::Type* type, const LayoutRules& rules, MatrixLayout matrixLayout, uint32_t depth);
    Result<TypeLayout> layoutStruct(ast::Type* type, const std::vector<FieldInfo>& fields, const LayoutRules& rules,
                                    uint32_t depth);
    Result<TypeLayout> layoutResource(ast::Type* type, uint32_t depth);
    MatrixLayout matrixLayoutOf(const ast::ModifierSet& modifiers) const;

    SemanticChecker& m_checker;
    LayoutOptions m_options;
};

}  // namespace facet::compiler::layout
