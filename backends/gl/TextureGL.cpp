#include "TextureGL.h"

#include <algorithm>

#include "FramebufferCacheGL.h"
#include "PipelineGL.h"

namespace facet::rhi::gl {

GlFormat glFormat(Format format) {
    switch (format) {
        case Format::RGBA8Unorm:
            return {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE};
        case Format::RGBA8Srgb:
            return {GL_SRGB8_ALPHA8, GL_RGBA, GL_UNSIGNED_BYTE};
        case Format::RGBA16Float:
            return {GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT};
        case Format::RGBA32Float:
            return {GL_RGBA32F, GL_RGBA, GL_FLOAT};
        case Format::R32Float:
            return {GL_R32F, GL_RED, GL_FLOAT};
        case Format::R32Uint:
            return {GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT};
        case Format::Depth32Float:
            return {GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT};
        case Format::R32Sint:
            return {GL_R32I, GL_RED_INTEGER, GL_INT};
        case Format::RGBA32Uint:
            return {GL_RGBA32UI, GL_RGBA_INTEGER, GL_UNSIGNED_INT};
        case Format::RGBA32Sint:
            return {GL_RGBA32I, GL_RGBA_INTEGER, GL_INT};
        case Format::Undefined:
            break;
    }
    return {GL_NONE, GL_NONE, GL_NONE};
}

TextureGL::TextureGL(DeviceGL& device, const TextureDesc& desc, GLuint name)
    : Texture(device, desc), m_name(name), m_format(glFormat(desc.format)) {}

Result<Ref<Texture>> TextureGL::create(DeviceGL& device, const TextureDesc& desc) {
    const GlFunctions& gl = device.gl();
    GlFormat format = glFormat(desc.format);
    device.takeError();
    GLuint name = 0;
    gl.CreateTextures(desc.type == TextureType::TextureCube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D, 1, &name);
    gl.TextureStorage2D(name, GLsizei(desc.mipLevels), format.internalFormat, GLsizei(desc.width),
                        GLsizei(desc.height));
    // Samplers always use a mipmapped minification filter (a sampler does not know its texture); clamping the
    // level range makes single-mip textures complete under it.
    gl.TextureParameteri(name, GL_TEXTURE_MAX_LEVEL, GLint(desc.mipLevels - 1));
    GLenum error = device.takeError();
    if (error != GL_NO_ERROR) {
        gl.DeleteTextures(1, &name);
        return makeError(
            "createTexture '" + desc.label + "': glTextureStorage2D failed (" +
            (error == GL_OUT_OF_MEMORY ? std::string("out of memory") : "GL error " + std::to_string(error)) + ")");
    }
    return Ref<Texture>(std::make_shared<TextureGL>(device, desc, name));
}

TextureGL::~TextureGL() {
    auto& device = static_cast<DeviceGL&>(this->device());
    device.makeCurrent();
    // Cached FBOs naming this texture must go before the name can be reused.
    device.framebuffers().forgetTexture(m_name);
    device.gl().DeleteTextures(1, &m_name);
}

void TextureGL::write(uint32_t mipLevel, uint32_t layer, const void* data) {
    const GlFunctions& gl = static_cast<DeviceGL&>(device()).gl();
    GLsizei width = GLsizei(mipWidth(mipLevel)), height = GLsizei(mipHeight(mipLevel));
    // GL_UNPACK_ALIGNMENT is 1 for the device's whole life (set at creation).
    if (m_desc.type == TextureType::TextureCube)
        gl.TextureSubImage3D(m_name, GLint(mipLevel), 0, 0, GLint(layer), width, height, 1, m_format.format,
                             m_format.type, data);
    else
        gl.TextureSubImage2D(m_name, GLint(mipLevel), 0, 0, width, height, m_format.format, m_format.type, data);
}

void TextureGL::read(uint32_t mipLevel, uint32_t layer, uint8_t* out, uint64_t size) {
    const GlFunctions& gl = static_cast<DeviceGL&>(device()).gl();
    gl.GetTextureSubImage(m_name, GLint(mipLevel), 0, 0, GLint(layer), GLsizei(mipWidth(mipLevel)),
                          GLsizei(mipHeight(mipLevel)), 1, m_format.format, m_format.type, GLsizei(size), out);
}

static GLenum glAddressMode(AddressMode mode) {
    switch (mode) {
        case AddressMode::Repeat:
            return GL_REPEAT;
        case AddressMode::MirroredRepeat:
            return GL_MIRRORED_REPEAT;
        case AddressMode::ClampToEdge:
            return GL_CLAMP_TO_EDGE;
        case AddressMode::ClampToBorder:
            return GL_CLAMP_TO_BORDER;
    }
    return GL_REPEAT;
}

SamplerGL::SamplerGL(DeviceGL& device, const SamplerDesc& desc, GLuint name) : Sampler(device, desc), m_name(name) {}

Result<Ref<Sampler>> SamplerGL::create(DeviceGL& device, const SamplerDesc& desc) {
    const GlFunctions& gl = device.gl();
    GLuint name = 0;
    gl.CreateSamplers(1, &name);
    // The minification filter always includes the mip filter; see TextureGL::create for single-mip textures.
    static constexpr GLenum kMinFilter[2][2] = {
        {GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR},  // min Nearest: mip Nearest, Linear
        {GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR},    // min Linear
    };
    gl.SamplerParameteri(name, GL_TEXTURE_MIN_FILTER, GLint(kMinFilter[int(desc.minFilter)][int(desc.mipFilter)]));
    gl.SamplerParameteri(name, GL_TEXTURE_MAG_FILTER, desc.magFilter == Filter::Linear ? GL_LINEAR : GL_NEAREST);
    gl.SamplerParameteri(name, GL_TEXTURE_WRAP_S, GLint(glAddressMode(desc.addressU)));
    gl.SamplerParameteri(name, GL_TEXTURE_WRAP_T, GLint(glAddressMode(desc.addressV)));
    gl.SamplerParameteri(name, GL_TEXTURE_WRAP_R, GLint(glAddressMode(desc.addressW)));
    gl.SamplerParameterf(name, GL_TEXTURE_MIN_LOD, desc.minLod);
    gl.SamplerParameterf(name, GL_TEXTURE_MAX_LOD, desc.maxLod);
    gl.SamplerParameterfv(name, GL_TEXTURE_BORDER_COLOR, desc.borderColor);
    if (desc.compareEnable) {
        gl.SamplerParameteri(name, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        gl.SamplerParameteri(name, GL_TEXTURE_COMPARE_FUNC, GLint(glCompareFunc(desc.compareOp)));
    }
    // Without the anisotropy extension the limit is 1 and the request is clamped away.
    if (device.hasAnisotropy())
        gl.SamplerParameterf(name, GL_TEXTURE_MAX_ANISOTROPY,
                             std::clamp(desc.maxAnisotropy, 1.0f, device.info().limits.maxSamplerAnisotropy));
    return Ref<Sampler>(std::make_shared<SamplerGL>(device, desc, name));
}

SamplerGL::~SamplerGL() {
    auto& device = static_cast<DeviceGL&>(this->device());
    device.makeCurrent();
    device.gl().DeleteSamplers(1, &m_name);
}

}  // namespace facet::rhi::gl
