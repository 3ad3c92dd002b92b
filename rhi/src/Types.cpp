#include "facet/rhi/Types.h"

namespace facet::rhi {

std::string_view backendName(Backend backend) {
    switch (backend) {
        case Backend::Vulkan: return "vulkan";
        case Backend::GlEgl: return "gl-egl";
        case Backend::GlOsmesa: return "gl-osmesa";
    }
    return "unknown";
}

bool parseBackend(std::string_view name, Backend& out) {
    for (Backend b : {Backend::Vulkan, Backend::GlEgl, Backend::GlOsmesa}) {
        if (backendName(b) == name) {
            out = b;
            return true;
        }
    }
    return false;
}

uint32_t formatTexelSize(Format format) {
    switch (format) {
        case Format::Undefined: return 0;
        case Format::RGBA8Unorm:
        case Format::RGBA8Srgb:
        case Format::R32Float:
        case Format::R32Uint:
        case Format::R32Sint:
        case Format::Depth32Float: return 4;
        case Format::RGBA16Float: return 8;
        case Format::RGBA32Float:
        case Format::RGBA32Uint:
        case Format::RGBA32Sint: return 16;
    }
    return 0;
}

bool isDepthFormat(Format format) { return format == Format::Depth32Float; }

std::string_view formatName(Format format) {
    switch (format) {
        case Format::Undefined: return "Undefined";
        case Format::RGBA8Unorm: return "RGBA8Unorm";
        case Format::RGBA8Srgb: return "RGBA8Srgb";
        case Format::RGBA16Float: return "RGBA16Float";
        case Format::RGBA32Float: return "RGBA32Float";
        case Format::R32Float: return "R32Float";
        case Format::R32Uint: return "R32Uint";
        case Format::Depth32Float: return "Depth32Float";
        case Format::R32Sint: return "R32Sint";
        case Format::RGBA32Uint: return "RGBA32Uint";
        case Format::RGBA32Sint: return "RGBA32Sint";
    }
    return "unknown";
}

uint32_t vertexFormatSize(VertexFormat format) {
    switch (format) {
        case VertexFormat::Float: return 4;
        case VertexFormat::Float2: return 8;
        case VertexFormat::Float3: return 12;
        case VertexFormat::Float4: return 16;
        case VertexFormat::UByte4Norm: return 4;
        case VertexFormat::Uint: return 4;
        case VertexFormat::Uint2: return 8;
        case VertexFormat::Uint4: return 16;
    }
    return 0;
}

std::string_view vertexFormatName(VertexFormat format) {
    switch (format) {
        case VertexFormat::Float: return "Float";
        case VertexFormat::Float2: return "Float2";
        case VertexFormat::Float3: return "Float3";
        case VertexFormat::Float4: return "Float4";
        case VertexFormat::UByte4Norm: return "UByte4Norm";
        case VertexFormat::Uint: return "Uint";
        case VertexFormat::Uint2: return "Uint2";
        case VertexFormat::Uint4: return "Uint4";
    }
    return "unknown";
}

}  // namespace facet::rhi
