#include "ParameterBlockGL.h"

#include <cstring>

#include "BufferGL.h"
#include "TextureGL.h"

namespace facet::rhi::gl {

namespace {

void setRange(ParameterBlockGL::BufferRanges& ranges, uint32_t index, const SlotBinding& binding) {
    const auto& buffer = static_cast<const BufferGL&>(*binding.buffer);
    ranges.names[index] = buffer.name();
    ranges.offsets[index] = GLintptr(binding.offset);
    // Size 0 means "to the end"; GL wants the byte count.
    ranges.sizes[index] = GLsizeiptr(binding.size ? binding.size : buffer.size() - binding.offset);
}

GLuint textureName(const Ref<Texture>& texture) { return texture ? static_cast<const TextureGL&>(*texture).name() : 0; }
GLuint samplerName(const Ref<Sampler>& sampler) { return sampler ? static_cast<const SamplerGL&>(*sampler).name() : 0; }

}  // namespace

ParameterBlockGL::ParameterBlockGL(DeviceGL& device, Ref<BlockLayout> layout)
    : ParameterBlock(device, std::move(layout)) {
    const BlockLayout& l = *m_layout;
    const uint32_t ubos = l.glRangeSize(GlBindingClass::UniformBuffer);
    const uint32_t ssbos = l.glRangeSize(GlBindingClass::StorageBuffer);
    m_textureUnitCount = l.glRangeSize(GlBindingClass::TextureUnit);
    m_imageCount = l.glRangeSize(GlBindingClass::ImageUnit);
    // One block of memory: 8-byte offsets and sizes first, then 4-byte names, then image bindings.
    const size_t bytes = 16 * size_t(ubos + ssbos) + 4 * size_t(ubos + ssbos + 2 * m_textureUnitCount) +
                         sizeof(ImageBinding) * m_imageCount;
    uint8_t* p = m_inline;
    if (bytes > kInlineBytes) {
        m_heapStorage = std::make_unique<uint64_t[]>((bytes + 7) / 8);
        p = reinterpret_cast<uint8_t*>(m_heapStorage.get());
    }
    std::memset(p, 0, bytes);
    auto take = [&p](size_t size) {
        uint8_t* at = p;
        p += size;
        return at;
    };
    m_uniformBuffers.count = ubos;
    m_storageBuffers.count = ssbos;
    m_uniformBuffers.offsets = reinterpret_cast<GLintptr*>(take(8 * ubos));
    m_uniformBuffers.sizes = reinterpret_cast<GLsizeiptr*>(take(8 * ubos));
    m_storageBuffers.offsets = reinterpret_cast<GLintptr*>(take(8 * ssbos));
    m_storageBuffers.sizes = reinterpret_cast<GLsizeiptr*>(take(8 * ssbos));
    m_uniformBuffers.names = reinterpret_cast<GLuint*>(take(4 * ubos));
    m_storageBuffers.names = reinterpret_cast<GLuint*>(take(4 * ssbos));
    m_textures = reinterpret_cast<GLuint*>(take(4 * m_textureUnitCount));
    m_samplers = reinterpret_cast<GLuint*>(take(4 * m_textureUnitCount));
    m_images = reinterpret_cast<ImageBinding*>(take(sizeof(ImageBinding) * m_imageCount));
    for (uint32_t i = 0; i < m_imageCount; ++i) new (&m_images[i]) ImageBinding{};
}

Result<Ref<ParameterBlock>> ParameterBlockGL::create(DeviceGL& device, const Ref<BlockLayout>& layout) {
    auto block = std::make_shared<ParameterBlockGL>(device, layout);
    if (layout->uniformSize() > 0) {
        Result<UniformArenaGL::Slot> slot = device.uniformArena().allocate(layout->uniformSize());
        if (!slot.ok()) return makeError("createParameterBlock '" + layout->name() + "': " + slot.message());
        block->m_uniformSlot = slot.value();
        block->m_uniformBuffers.names[0] = slot.value().buffer;
        block->m_uniformBuffers.offsets[0] = GLintptr(slot.value().offset);
        block->m_uniformBuffers.sizes[0] = GLsizeiptr(layout->uniformSize());
    }
    return Ref<ParameterBlock>(std::move(block));
}

ParameterBlockGL::~ParameterBlockGL() {
    // The slot is reused only by later blocks; no in-flight work can still read it, because command lists
    // keep the blocks they bind alive until their submission completes.
    if (m_uniformSlot.buffer) static_cast<DeviceGL&>(device()).uniformArena().release(m_uniformSlot);
    for (GLuint texture : m_bufferTextures)
        if (texture) static_cast<DeviceGL&>(device()).gl().DeleteTextures(1, &texture);
}

Status ParameterBlockGL::commitImpl() {
    // The neutral commit() refused if in-flight work still reads this block, so overwriting its slot of the
    // coherent mapping is safe and needs no GL call.
    if (m_uniformSlot.data) std::memcpy(m_uniformSlot.data, m_uniformData.data(), m_uniformData.size());
    if (!resourcesChanged()) return {};  // the binding arrays already name these objects
    const BlockLayout& layout = *m_layout;
    const GlFunctions& gl = static_cast<DeviceGL&>(device()).gl();
    uint32_t texelElement = 0;  // the buffer textures are numbered over the texel buffer slots' elements
    for (uint32_t slot = 0; slot < layout.slotCount(); ++slot) {
        const SlotDesc& desc = layout.slot(slot);
        for (uint32_t e = 0; e < desc.count; ++e) {
            const SlotBinding& b = binding(slot, e);
            uint32_t index = desc.glIndex + e;
            switch (desc.kind) {
                case SlotKind::UniformBuffer:
                    setRange(m_uniformBuffers, index, b);
                    break;
                case SlotKind::StorageBuffer:
                    setRange(m_storageBuffers, index, b);
                    break;
                case SlotKind::CombinedTextureSampler:
                    m_textures[index] = textureName(b.texture);
                    m_samplers[index] = samplerName(b.sampler);
                    break;
                case SlotKind::StorageImage: {
                    const auto& texture = static_cast<const TextureGL&>(*b.texture);
                    // A cube storage image is bound layered (imageCube sees all six faces).
                    bool cube = texture.desc().type == TextureType::TextureCube;
                    m_images[index] = ImageBinding{texture.name(), GLint(b.mipLevel),
                                                   GLboolean(cube ? GL_TRUE : GL_FALSE), texture.internalFormat()};
                    break;
                }
                case SlotKind::UniformTexelBuffer:
                case SlotKind::StorageTexelBuffer: {
                    // A buffer texture over the range, in the slot's format (samplerBuffer / imageBuffer).
                    if (m_bufferTextures.size() <= texelElement) m_bufferTextures.resize(texelElement + 1, 0);
                    GLuint& texture = m_bufferTextures[texelElement++];
                    if (!texture) gl.CreateTextures(GL_TEXTURE_BUFFER, 1, &texture);
                    const auto& buffer = static_cast<const BufferGL&>(*b.buffer);
                    const GLenum format = glFormat(b.format).internalFormat;
                    gl.TextureBufferRange(texture, format, buffer.name(), GLintptr(b.offset),
                                          GLsizeiptr(b.size ? b.size : buffer.size() - b.offset));
                    if (desc.kind == SlotKind::UniformTexelBuffer) {
                        m_textures[index] = texture;
                        m_samplers[index] = 0;
                    } else {
                        m_images[index] = ImageBinding{texture, 0, GL_FALSE, format};
                    }
                    break;
                }
                case SlotKind::SampledTexture:
                case SlotKind::Sampler:
                    break;  // bound through the combined pairs below
            }
        }
    }
    for (const CombinedPair& pair : layout.desc().combinedPairs) {
        m_textures[pair.glUnit] = textureName(binding(pair.textureSlot, pair.textureElement).texture);
        m_samplers[pair.glUnit] = pair.samplerSlot == CombinedPair::kNoSampler
                                      ? 0
                                      : samplerName(binding(pair.samplerSlot, pair.samplerElement).sampler);
    }
    return {};
}

}  // namespace facet::rhi::gl
