#pragma once
// GL textures (immutable storage, GL_TEXTURE_2D or GL_TEXTURE_CUBE_MAP) and sampler objects.
#include "DeviceGL.h"
#include "facet/rhi/Resources.h"

namespace facet::rhi::gl {

/// How a Format is stored (internal format) and transferred (client format and type).
struct GlFormat {
    GLenum internalFormat;
    GLenum format;
    GLenum type;
};
GlFormat glFormat(Format format);

class TextureGL final : public Texture {
public:
    static Result<Ref<Texture>> create(DeviceGL& device, const TextureDesc& desc);
    TextureGL(DeviceGL& device, const TextureDesc& desc, GLuint name);
    ~TextureGL() override;

    GLuint name() const { return m_name; }
    GLenum internalFormat() const { return m_format.internalFormat; }
    const GlFormat& format() const { return m_format; }

    /// Device::writeTexture / readTexture: one mip of one layer, rows tightly packed, row 0 first as stored
    /// (no flip: with the lower-left clip origin GL row 0 holds NDC y = -1, exactly as Vulkan's row 0 does).
    void write(uint32_t mipLevel, uint32_t layer, const void* data);
    void read(uint32_t mipLevel, uint32_t layer, uint8_t* out, uint64_t size);

private:
    GLuint m_name;
    GlFormat m_format;
};

class SamplerGL final : public Sampler {
public:
    static Result<Ref<Sampler>> create(DeviceGL& device, const SamplerDesc& desc);
    SamplerGL(DeviceGL& device, const SamplerDesc& desc, GLuint name);
    ~SamplerGL() override;
    GLuint name() const { return m_name; }

private:
    GLuint m_name;
};

}  // namespace facet::rhi::gl
