#pragma once
// A parameter block on GL: a slot of the device's uniform arena for its uniform data (when the layout has any)
// and, after commit, the GL names of everything it binds, as one compact array per binding class indexed by
// the binding's position inside the block's range. All arrays share one allocation (inline in the object for
// usual blocks) so binding a block per draw touches a cache line or two: a few multi-bind calls at the
// program's per-class bases (CommandReplayGL), with no lookup, string or allocation.
#include <cstdint>
#include <memory>
#include <vector>

#include "DeviceGL.h"
#include "UniformArenaGL.h"
#include "facet/rhi/ParameterBlock.h"

namespace facet::rhi::gl {

class ParameterBlockGL final : public ParameterBlock {
public:
    static Result<Ref<ParameterBlock>> create(DeviceGL& device, const Ref<BlockLayout>& layout);
    ParameterBlockGL(DeviceGL& device, Ref<BlockLayout> layout);
    ~ParameterBlockGL() override;

    /// One class of buffer bindings, as glBindBuffersRange takes them. Entry 0 of the uniform class is the
    /// block's own uniform data when it has any.
    struct BufferRanges {
        GLuint* names = nullptr;
        GLintptr* offsets = nullptr;
        GLsizeiptr* sizes = nullptr;
        uint32_t count = 0;
    };
    /// One image unit (glBindImageTexture arguments).
    struct ImageBinding {
        GLuint texture = 0;
        GLint level = 0;
        GLboolean layered = GL_FALSE;
        GLenum format = GL_RGBA8;
        bool operator==(const ImageBinding&) const = default;
    };

    const BufferRanges& uniformBuffers() const { return m_uniformBuffers; }
    const BufferRanges& storageBuffers() const { return m_storageBuffers; }
    uint32_t textureUnitCount() const { return m_textureUnitCount; }
    const GLuint* textures() const { return m_textures; }  // per texture unit
    const GLuint* samplers() const { return m_samplers; }  // per texture unit, 0 = none
    uint32_t imageCount() const { return m_imageCount; }
    const ImageBinding* images() const { return m_images; }

protected:
    Status commitImpl() override;

private:
    static constexpr size_t kInlineBytes = 128;

    UniformArenaGL::Slot m_uniformSlot;
    BufferRanges m_uniformBuffers, m_storageBuffers;
    uint32_t m_textureUnitCount = 0, m_imageCount = 0;
    GLuint* m_textures = nullptr;
    GLuint* m_samplers = nullptr;
    ImageBinding* m_images = nullptr;
    std::unique_ptr<uint64_t[]> m_heapStorage;  // only when the arrays outgrow m_inline
    /// The buffer textures of texel buffer slots (by slot element, 0 = none yet), owned by the block.
    std::vector<GLuint> m_bufferTextures;
    alignas(8) uint8_t m_inline[kInlineBytes];
};

}  // namespace facet::rhi::gl
