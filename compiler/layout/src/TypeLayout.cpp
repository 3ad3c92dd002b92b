// Walks a concrete type with a LayoutRules object. Struct fields come from SemanticChecker::fieldsOf, which
// substitutes generic arguments and normalises associated types, so `LightArray<PointLight, 4>` and a field of
// type `M.Pattern` in `Stack<TexturedLambertian>` are laid out as the concrete types they are.
#include "facet/compiler/layout/TypeLayout.h"

#include <algorithm>

namespace facet::compiler::layout {

using namespace ast;

namespace {

constexpr uint32_t kMaxDepth = 64;  // nesting of fields and arrays (a struct holding itself stops here)

Error notConcrete(Type* type, const char* what) {
    return makeError("type '" + typeName(type) + "' is not concrete (" + what +
                     "): its layout is known once it is specialized");
}

Error inField(std::string_view field, Type* owner, const Error& inner) {
    std::string where = owner ? " of '" + typeName(owner) + "'" : std::string();
    return makeError("field '" + std::string(field) + "'" + where + ": " + inner.message);
}

TextureShape shapeOf(ResourceKind kind) {
    switch (combinedTextureKind(kind)) {
        case ResourceKind::Texture1D:
        case ResourceKind::RWTexture1D:
            return TextureShape::Texture1D;
        case ResourceKind::Texture1DArray:
        case ResourceKind::RWTexture1DArray:
            return TextureShape::Texture1DArray;
        case ResourceKind::Texture2D:
        case ResourceKind::RWTexture2D:
            return TextureShape::Texture2D;
        case ResourceKind::Texture2DArray:
        case ResourceKind::RWTexture2DArray:
            return TextureShape::Texture2DArray;
        case ResourceKind::Texture3D:
        case ResourceKind::RWTexture3D:
            return TextureShape::Texture3D;
        case ResourceKind::TextureCube:
            return TextureShape::TextureCube;
        case ResourceKind::TextureCubeArray:
            return TextureShape::TextureCubeArray;
        default:
            return TextureShape::None;
    }
}

}  // namespace

const char* layoutKindName(LayoutKind kind) {
    switch (kind) {
        case LayoutKind::Scalar:
            return "scalar";
        case LayoutKind::Vector:
            return "vector";
        case LayoutKind::Matrix:
            return "matrix";
        case LayoutKind::Array:
            return "array";
        case LayoutKind::Struct:
            return "struct";
        case LayoutKind::Resource:
            return "resource";
        case LayoutKind::ConstantBuffer:
            return "ConstantBuffer";
        case LayoutKind::ParameterBlock:
            return "ParameterBlock";
    }
    return "?";
}

const char* textureShapeName(TextureShape shape) {
    switch (shape) {
        case TextureShape::None:
            return "none";
        case TextureShape::Texture1D:
            return "Texture1D";
        case TextureShape::Texture1DArray:
            return "Texture1DArray";
        case TextureShape::Texture2D:
            return "Texture2D";
        case TextureShape::Texture2DArray:
            return "Texture2DArray";
        case TextureShape::Texture3D:
            return "Texture3D";
        case TextureShape::TextureCube:
            return "TextureCube";
        case TextureShape::TextureCubeArray:
            return "TextureCubeArray";
    }
    return "?";
}

const TypeLayout* TypeLayout::findField(std::string_view fieldName) const {
    for (const TypeLayout& f : fields)
        if (f.name == fieldName) return &f;
    return nullptr;
}

MatrixLayout TypeLayoutBuilder::matrixLayoutOf(const ModifierSet& modifiers) const {
    if (modifiers.has(ModifierKind::RowMajor)) return MatrixLayout::RowMajor;
    if (modifiers.has(ModifierKind::ColumnMajor)) return MatrixLayout::ColumnMajor;
    return m_options.defaultMatrixLayout;
}

Result<TypeLayout> TypeLayoutBuilder::layoutOf(Type* type, const LayoutRules& rules) {
    return layoutNode(type, rules, m_options.defaultMatrixLayout, 0);
}

Result<TypeLayout> TypeLayoutBuilder::layoutOfFields(const std::vector<FieldInfo>& fields, const LayoutRules& rules,
                                                     std::string name) {
    Result<TypeLayout> r = layoutStruct(nullptr, fields, rules, 0);
    if (r.ok()) r.value().name = std::move(name);
    return r;
}

Result<TypeLayout> TypeLayoutBuilder::layoutNode(Type* type, const LayoutRules& rules, MatrixLayout matrixLayout,
                                                 uint32_t depth) {
    if (type == nullptr) return makeError("no type to lay out");
    if (depth > kMaxDepth)
        return makeError("type '" + typeName(type) + "' nests too deeply (does a struct hold itself?)");
    TypeLayout node;
    node.type = type;
    switch (type->kind) {
        case TypeKind::Scalar: {
            SizeAlign sa = rules.scalarLayout(type->scalar);
            node.kind = LayoutKind::Scalar;
            node.size = sa.size;
            node.alignment = sa.alignment;
            node.hasData = true;
            return node;
        }
        case TypeKind::Enum: {  // stored as its underlying type
            SizeAlign sa = rules.scalarLayout(ast::enumScalar(type));
            node.kind = LayoutKind::Scalar;
            node.size = sa.size;
            node.alignment = sa.alignment;
            node.hasData = true;
            return node;
        }
        case TypeKind::Vector: {
            if (type->hasSymbolicDims()) return notConcrete(type, "its size is a generic parameter");
            SizeAlign sa = rules.vectorLayout(type->scalar, type->cols);
            node.kind = LayoutKind::Vector;
            node.size = sa.size;
            node.alignment = sa.alignment;
            node.hasData = true;
            return node;
        }
        case TypeKind::Matrix: {
            if (type->hasSymbolicDims()) return notConcrete(type, "its size is a generic parameter");
            MatrixShape m = rules.matrixLayout(type->scalar, type->rows, type->cols, matrixLayout);
            node.kind = LayoutKind::Matrix;
            node.size = m.sizeAlign.size;
            node.alignment = m.sizeAlign.alignment;
            node.matrixStride = m.stride;
            node.matrixLayout = matrixLayout;
            node.hasData = true;
            return node;
        }
        case TypeKind::Array: {
            if (type->count.isSymbolic()) return notConcrete(type, "its length is a generic parameter");
            if (type->count.isConst() && type->count.value <= 0)
                return makeError("array type '" + typeName(type) + "' has no elements");
            Result<TypeLayout> elem = layoutNode(type->element, rules, matrixLayout, depth + 1);
            if (!elem) return elem.error();
            node.kind = LayoutKind::Array;
            node.unsized = !type->count.isConst();
            node.arrayCount = node.unsized ? 0 : uint32_t(type->count.value);
            node.hasData = elem->hasData;
            node.hasResources = elem->hasResources;
            if (elem->hasData) {
                SizeAlign e{elem->size, elem->alignment};
                node.arrayStride = rules.arrayStride(e);
                node.alignment = rules.arrayAlignment(e);
                node.size = node.arrayStride * node.arrayCount;  // an unsized array adds nothing here
            }
            node.element.push_back(std::move(elem.value()));
            return node;
        }
        case TypeKind::Struct:
            return layoutStruct(type, m_checker.fieldsOf(type), rules, depth);
        case TypeKind::Resource:
            return layoutResource(type, depth);
        case TypeKind::GenericParam:
            return notConcrete(type, "a generic parameter");
        case TypeKind::Associated:
            return notConcrete(type, "an associated type of a generic parameter");
        case TypeKind::This:
            return notConcrete(type, "'This' of an interface");
        case TypeKind::Interface:
            return makeError("type '" + typeName(type) +
                             "' is an interface: only a concrete type conforming to it has a layout");
        case TypeKind::Error:
            return makeError("the type was not resolved (an error was reported for it)");
        default:
            return makeError("'" + typeName(type) + "' is not a data type");
    }
}

Result<TypeLayout> TypeLayoutBuilder::layoutStruct(Type* type, const std::vector<FieldInfo>& fields,
                                                   const LayoutRules& rules, uint32_t depth) {
    TypeLayout node;
    node.type = type;
    node.kind = LayoutKind::Struct;
    uint32_t offset = 0;
    uint32_t largest = 1;
    for (const FieldInfo& f : fields) {
        Result<TypeLayout> field = layoutNode(f.type, rules, matrixLayoutOf(f.modifiers), depth + 1);
        if (!field) return inField(f.name, type, field.error());
        TypeLayout& fl = field.value();
        fl.name = std::string(f.name);
        // A field without plain data (a texture, a struct of resources) takes no bytes and moves nothing:
        // the emitted GLSL has no member for it.
        if (fl.hasData) {
            offset = alignUp(offset, fl.alignment);
            fl.offset = offset;
            offset += fl.size;
            largest = std::max(largest, fl.alignment);
            node.hasData = true;
        }
        node.hasResources |= fl.hasResources;
        node.fields.push_back(std::move(fl));
    }
    if (node.hasData) {
        node.alignment = rules.structAlignment(largest);
        node.size = alignUp(offset, node.alignment);
    }
    return node;
}

Result<TypeLayout> TypeLayoutBuilder::layoutResource(Type* type, uint32_t depth) {
    TypeLayout node;
    node.type = type;
    node.kind = LayoutKind::Resource;
    node.hasResources = true;
    node.textureShape = shapeOf(type->resource);
    switch (type->resource) {
        case ResourceKind::Texture1D:
        case ResourceKind::Texture1DArray:
        case ResourceKind::Texture2D:
        case ResourceKind::Texture2DArray:
        case ResourceKind::Texture3D:
        case ResourceKind::TextureCube:
        case ResourceKind::TextureCubeArray:
            node.resourceClass = ResourceClass::SampledTexture;
            return node;
        case ResourceKind::RWTexture1D:
        case ResourceKind::RWTexture1DArray:
        case ResourceKind::RWTexture2D:
        case ResourceKind::RWTexture2DArray:
        case ResourceKind::RWTexture3D:
            node.resourceClass = ResourceClass::StorageImage;
            node.writable = true;
            return node;
        case ResourceKind::SamplerState:
            node.resourceClass = ResourceClass::Sampler;
            return node;
        case ResourceKind::SamplerComparisonState:
            node.resourceClass = ResourceClass::Sampler;
            node.comparison = true;
            return node;
        case ResourceKind::ByteAddressBuffer:
        case ResourceKind::RWByteAddressBuffer:
            node.resourceClass = ResourceClass::StorageBuffer;
            node.writable = type->resource == ResourceKind::RWByteAddressBuffer;
            return node;
        case ResourceKind::StructuredBuffer:
        case ResourceKind::RWStructuredBuffer: {
            node.resourceClass = ResourceClass::StorageBuffer;
            node.writable = type->resource == ResourceKind::RWStructuredBuffer;
            // Storage buffers are std430 whatever rule the enclosing block uses.
            Result<TypeLayout> elem =
                layoutNode(type->element, LayoutRules::std430(), m_options.defaultMatrixLayout, depth + 1);
            if (!elem) return makeError("element of '" + typeName(type) + "': " + elem.error().message);
            if (elem->hasResources)
                return makeError("element of '" + typeName(type) +
                                 "' holds resources; a buffer element holds plain data only");
            node.element.push_back(std::move(elem.value()));
            return node;
        }
        case ResourceKind::ConstantBuffer:
        case ResourceKind::ParameterBlock: {
            node.kind = type->resource == ResourceKind::ConstantBuffer ? LayoutKind::ConstantBuffer
                                                                       : LayoutKind::ParameterBlock;
            // Their plain data is a uniform buffer of its own: std140 whatever rule the parent uses.
            Result<TypeLayout> elem =
                layoutNode(type->element, LayoutRules::std140(), m_options.defaultMatrixLayout, depth + 1);
            if (!elem) return makeError("element of '" + typeName(type) + "': " + elem.error().message);
            node.element.push_back(std::move(elem.value()));
            return node;
        }
        case ResourceKind::Buffer:
        case ResourceKind::RWBuffer:
            // A texel buffer: Vulkan UNIFORM/STORAGE_TEXEL_BUFFER, GL a buffer texture on a texture or image unit.
            node.resourceClass = ResourceClass::TexelBuffer;
            node.writable = type->resource == ResourceKind::RWBuffer;
            return node;
        case ResourceKind::String:
            return makeError("'string' has no layout");
        case ResourceKind::Sampler1D:
        case ResourceKind::Sampler1DArray:
        case ResourceKind::Sampler2D:
        case ResourceKind::Sampler2DArray:
        case ResourceKind::Sampler3D:
        case ResourceKind::SamplerCube:
        case ResourceKind::SamplerCubeArray:
            // One binding holding the texture and its sampler (Vulkan COMBINED_IMAGE_SAMPLER, a GL texture unit).
            node.resourceClass = ResourceClass::CombinedTextureSampler;
            return node;
        case ResourceKind::RaytracingAccelerationStructure:
            // No binding on these targets (no ray tracing): a module declaring one still lays out, and code
            // that reaches it is refused by the GLSL emitter (E0002).
            node.hasResources = false;
            return node;
        case ResourceKind::Optional:
            return makeError("'" + typeName(type) + "' is a value of code, not a shader parameter: it has no layout");
    }
    return makeError("'" + typeName(type) + "' has no layout");
}

}  // namespace facet::compiler::layout
