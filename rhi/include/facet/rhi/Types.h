#pragma once
// Plain enums and flag sets shared by every RHI object. No behaviour lives here.
#include <cstdint>
#include <memory>
#include <string_view>
#include <type_traits>

#include "facet/common/ShaderStage.h"

namespace facet::rhi {

/// RHI objects are reference counted; a command list keeps what it uses alive until the GPU is done with it.
template <class T>
using Ref = std::shared_ptr<T>;

enum class Backend : uint8_t { Vulkan, GlEgl, GlOsmesa };

/// "vulkan", "gl-egl", "gl-osmesa": the names used on command lines and in test names.
std::string_view backendName(Backend backend);
/// Parses a backend name; returns false when the name is unknown.
bool parseBackend(std::string_view name, Backend& out);
inline bool isGl(Backend backend) { return backend != Backend::Vulkan; }

enum class Format : uint8_t {
    Undefined,
    RGBA8Unorm,
    RGBA8Srgb,
    RGBA16Float,
    RGBA32Float,
    R32Float,
    R32Uint,
    Depth32Float,
    R32Sint,     // the element formats of typed buffers (Buffer<int>, RWBuffer<uint4> ...) and storage images
    RGBA32Uint,
    RGBA32Sint,
};
/// Bytes per texel of a format (0 for Undefined).
uint32_t formatTexelSize(Format format);
bool isDepthFormat(Format format);
std::string_view formatName(Format format);

/// Bit sets: combine with |, test with hasFlag.
template <class E>
constexpr E operator|(E a, E b) requires std::is_enum_v<E> && requires { E::FlagSet; } {
    return E(uint32_t(a) | uint32_t(b));
}
template <class E>
constexpr bool hasFlag(E set, E flag) requires std::is_enum_v<E> && requires { E::FlagSet; } {
    return (uint32_t(set) & uint32_t(flag)) != 0;
}

enum class BufferUsage : uint32_t {
    None = 0,
    Vertex = 1 << 0,
    Index = 1 << 1,
    Uniform = 1 << 2,
    Storage = 1 << 3,
    CopySource = 1 << 4,
    CopyDestination = 1 << 5,
    FlagSet = 0,  // marks the enum as a flag set for operator|
};

/// Where a buffer's memory lives. Host-visible buffers can be mapped for their whole lifetime.
enum class MemoryLocation : uint8_t {
    DeviceLocal,   // written with Device::writeBuffer, read with Device::readBuffer
    HostUpload,    // mappable, CPU writes / GPU reads
    HostReadback,  // mappable, GPU writes / CPU reads
};

enum class TextureUsage : uint32_t {
    None = 0,
    Sampled = 1 << 0,
    RenderTarget = 1 << 1,  // color or depth attachment, decided by the format
    Storage = 1 << 2,
    CopySource = 1 << 3,
    CopyDestination = 1 << 4,
    FlagSet = 0,
};

enum class TextureType : uint8_t { Texture2D, TextureCube };

enum class Filter : uint8_t { Nearest, Linear };
enum class AddressMode : uint8_t { Repeat, MirroredRepeat, ClampToEdge, ClampToBorder };
enum class CompareOp : uint8_t { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };

/// The project's one stage enumeration, shared with the compiler (facet/common/ShaderStage.h, shaderStageName).
using ShaderStage = facet::ShaderStage;

enum class ShaderStageFlags : uint32_t {
    None = 0,
    Vertex = 1 << 0,
    Fragment = 1 << 1,
    Compute = 1 << 2,
    AllGraphics = Vertex | Fragment,
    All = Vertex | Fragment | Compute,
    FlagSet = 0,
};

enum class PrimitiveTopology : uint8_t { TriangleList, TriangleStrip, LineList, LineStrip, PointList };
enum class CullMode : uint8_t { None, Front, Back };
enum class FrontFace : uint8_t { CounterClockwise, Clockwise };
enum class BlendFactor : uint8_t {
    Zero, One, SrcColor, OneMinusSrcColor, SrcAlpha, OneMinusSrcAlpha, DstColor, OneMinusDstColor, DstAlpha,
    OneMinusDstAlpha,
};
enum class BlendOp : uint8_t { Add, Subtract, ReverseSubtract, Min, Max };
enum class IndexFormat : uint8_t { Uint16, Uint32 };

enum class VertexFormat : uint8_t { Float, Float2, Float3, Float4, UByte4Norm, Uint, Uint2, Uint4 };
uint32_t vertexFormatSize(VertexFormat format);
/// "Float3", "UByte4Norm": the enumerator's name, for messages.
std::string_view vertexFormatName(VertexFormat format);

enum class LoadOp : uint8_t { Load, Clear, DontCare };
enum class StoreOp : uint8_t { Store, DontCare };

/// Severity of a message from the backend's own checking (Vulkan validation layer, GL debug output) or the RHI.
enum class MessageSeverity : uint8_t { Info, Warning, Error };

}  // namespace facet::rhi
