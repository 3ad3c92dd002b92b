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
        default:
            static const char* const names[] = {"bool", "int8_t", "uint8_t", "int16_t", "uint16_t", "int",
                                                "uint", "int64_t", "uint64_t", "float16_t", "float", "double"};
            return sizedScalar(kind, at) ? names[unsigned(kind)] : "int";
    }
    return "int";
}

bool GlslWriter::sizedScalar(ScalarKind kind, SourceLoc at) {
    // Types of other widths: on Vulkan through GL_EXT_shader_explicit_arithmetic_types (the SPIR-V Int8,
    // Int16, Int64 and Float16 capabilities, which the Vulkan backend enables where the device has them);
    // on GL, 64-bit integers through GL_ARB_gpu_shader_int64, and no 8- or 16-bit types (GLSL 450 core on
    // llvmpipe has neither GL_AMD_gpu_shader_half_float nor GL_AMD_gpu_shader_int16).
    const bool is64 = kind == ScalarKind::Int64 || kind == ScalarKind::UInt64;
    if (vulkan()) {
        needExtension(kind == ScalarKind::Half ? "GL_EXT_shader_explicit_arithmetic_types_float16"
                      : is64                   ? "GL_EXT_shader_explicit_arithmetic_types_int64"
                      : kind == ScalarKind::Int16 || kind == ScalarKind::UInt16
                          ? "GL_EXT_shader_explicit_arithmetic_types_int16"
                          : "GL_EXT_shader_explicit_arithmetic_types_int8");
        if (!is64)
            needExtension(kind == ScalarKind::Int8 || kind == ScalarKind::UInt8 ? "GL_EXT_shader_8bit_storage"
                                                                                 : "GL_EXT_shader_16bit_storage");
        return true;
    }
    if (is64) {
        needExtension("GL_ARB_gpu_shader_int64");
        return true;
    }
    m_failed = true;
    if (m_reportedWidths & (1u << unsigned(kind))) return false;  // once per type
    m_reportedWidths |= 1u << unsigned(kind);
    m_diagnostics.report(DiagCode::NotAvailableYet, SourceSpan{at, 0},
                         std::string("the type '") + ast::scalarName(kind) +
                             "' is not available on the GL target: OpenGL 4.5 (GLSL 450 core) has no " +
                             (kind == ScalarKind::Half ? "16-bit floats" : kind == ScalarKind::Int16 || kind == ScalarKind::UInt16 ? "16-bit integers" : "8-bit integers") +
                             "; use the Vulkan target, or a 32-bit type");
    return false;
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
        default: {
            if (!sizedScalar(kind, at)) return "vec" + n;
            static const char* const prefixes[] = {"", "i8", "u8", "i16", "u16", "", "", "i64", "u64", "f16"};
            return std::string(prefixes[unsigned(kind)]) + "vec" + n;
        }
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
            if (ast::isCombinedSampler(type->resource)) return textureTypeName(type, "sampler", false, at);
            if (type->resource == ast::ResourceKind::RaytracingAccelerationStructure)
                return rayTracingUnavailable(at, "RaytracingAccelerationStructure"), "int";
            return unsupported(at, "the resource type " + ast::typeName(type) + " as a value"), "int";
        default:
            return unsupported(at, "the type " + ast::typeName(type)), "int";
    }
}

std::string GlslWriter::textureTypeName(const ir::Type* resource, const char* kind, bool shadow, SourceLoc at) {
    using RK = ast::ResourceKind;
    std::string shape;
    switch (ast::combinedTextureKind(resource->resource)) {
        case RK::Texture1D:
        case RK::RWTexture1D:
            shape = "1D";
            break;
        case RK::Texture1DArray:
        case RK::RWTexture1DArray:
            shape = "1DArray";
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
    // unorm / snorm texels: 8 bits per channel, normalized (the RHI's RGBA8Unorm for unorm float4).
    if (channels && ast::texelNormOf(image) != ast::TexelNorm::None)
        return std::string(channels) + (ast::texelNormOf(image) == ast::TexelNorm::Unorm ? "8" : "8_snorm");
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
