// GLSL type names. HLSL floatRxC is GLSL matRxC: R columns of C components, each column one HLSL row
// (docs/layout.md), so memory, `m[i]` and the layout's matrix stride agree.
#include "GlslWriter.h"

namespace facet::compiler::targets {

std::string GlslWriter::scalarTypeName(ScalarKind kind, SourceLoc at) {
    switch (kind) {
        case ScalarKind::Bool:
            return "bool";
        case ScalarKind::Int:
            return "int";
        case ScalarKind::UInt:
            return "uint";
        case ScalarKind::Float:
            return "float";
        case ScalarKind::Double:
            return "double";
        case ScalarKind::Half:
            return unsupported(at, "half (16-bit floats)"), "float";
        case ScalarKind::Int64:
        case ScalarKind::UInt64:
            return unsupported(at, "64-bit integers"), "int";
    }
    return "int";
}

std::string GlslWriter::vectorTypeName(ScalarKind kind, uint32_t size, SourceLoc at) {
    if (size == 1) return scalarTypeName(kind, at);
    const std::string n = std::to_string(size);
    switch (kind) {
        case ScalarKind::Bool:
            return "bvec" + n;
        case ScalarKind::Int:
            return "ivec" + n;
        case ScalarKind::UInt:
            return "uvec" + n;
        case ScalarKind::Float:
            return "vec" + n;
        case ScalarKind::Double:
            return "dvec" + n;
        default:
            return scalarTypeName(kind, at), "vec" + n;
    }
}

std::string GlslWriter::typeName(const ir::Type* type, SourceLoc at) {
    if (!type) return internalError(at, "a missing type"), "int";
    switch (type->kind) {
        case TypeKind::Void:
            return "void";
        case TypeKind::Scalar:
            return scalarTypeName(type->scalar, at);
        case TypeKind::Enum:
            return scalarTypeName(ast::enumScalar(type), at);
        case TypeKind::Vector:
            return vectorTypeName(type->scalar, type->cols, at);
        case TypeKind::Matrix: {
            std::string prefix = type->scalar == ScalarKind::Double ? "dmat" : "mat";
            // GLSL has float and double matrices only: an integer or bool matrix is an array of its rows
            // (GlslIntegerMatrices.cpp), which has the layout's memory too (rows matrixStride apart).
            if (type->scalar != ScalarKind::Float && type->scalar != ScalarKind::Double)
                return vectorTypeName(type->scalar, type->cols, at) + "[" + std::to_string(type->rows) + "]";
            if (type->rows == type->cols) return prefix + std::to_string(type->rows);
            return prefix + std::to_string(type->rows) + "x" + std::to_string(type->cols);
        }
        case TypeKind::Array: {
            std::string dims;
            const ir::Type* t = type;
            for (; t->kind == TypeKind::Array; t = t->element) {
                if (!t->count.isConst())
                    dims += "[]";
                else
                    dims += "[" + std::to_string(t->count.value) + "]";
            }
            return typeName(t, at) + dims;
        }
        case TypeKind::Struct:
            return structName(type, at);
        case TypeKind::Resource:
            switch (type->resource) {
                case ast::ResourceKind::SamplerState:
                    return "sampler";
                case ast::ResourceKind::SamplerComparisonState:
                    return "samplerShadow";
                default:
                    break;
            }
            if (type->resource <= ast::ResourceKind::TextureCubeArray)
                return textureTypeName(type, "texture", false, at);
            return unsupported(at, "the resource type " + ast::typeName(type) + " as a value"), "int";
        default:
            return unsupported(at, "the type " + ast::typeName(type)), "int";
    }
}

std::string GlslWriter::textureTypeName(const ir::Type* resource, const char* kind, bool shadow, SourceLoc at) {
    using RK = ast::ResourceKind;
    std::string shape;
    switch (resource->resource) {
        case RK::Texture1D:
        case RK::RWTexture1D:
            shape = "1D";
            break;
        case RK::Texture2D:
        case RK::RWTexture2D:
            shape = "2D";
            break;
        case RK::Texture2DArray:
        case RK::RWTexture2DArray:
            shape = "2DArray";
            break;
        case RK::Texture3D:
        case RK::RWTexture3D:
            shape = "3D";
            break;
        case RK::TextureCube:
            shape = "Cube";
            break;
        case RK::TextureCubeArray:
            shape = "CubeArray";
            break;
        default:
            return unsupported(at, "the resource type " + ast::typeName(resource)), "int";
    }
    std::string prefix;
    if (resource->element) {
        if (resource->element->scalar == ScalarKind::Int)
            prefix = "i";
        else if (resource->element->scalar == ScalarKind::UInt)
            prefix = "u";
        else if (resource->element->scalar != ScalarKind::Float)
            unsupported(at, "textures of " + ast::typeName(resource->element));
    }
    return prefix + kind + shape + (shadow ? "Shadow" : "");
}

std::string GlslWriter::imageFormat(const ir::Type* image, SourceLoc at) {
    const ir::Type* e = image->element;
    if (!e) return unsupported(at, "an image without an element type"), "rgba32f";
    const uint32_t n = e->kind == TypeKind::Vector ? e->cols : 1;
    const char* channels = n == 1 ? "r" : n == 2 ? "rg" : n == 4 ? "rgba" : nullptr;
    if (!channels)
        return unsupported(at, "storage images of " + ast::typeName(e) + " (no GLSL image format has 3 channels)"),
               "rgba32f";
    switch (e->scalar) {
        case ScalarKind::Float:
            return std::string(channels) + "32f";
        case ScalarKind::Int:
            return std::string(channels) + "32i";
        case ScalarKind::UInt:
            return std::string(channels) + "32ui";
        default:
            return unsupported(at, "storage images of " + ast::typeName(e)), "rgba32f";
    }
}

}  // namespace facet::compiler::targets
