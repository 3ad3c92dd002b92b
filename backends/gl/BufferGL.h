#pragma once
// A GL buffer object with immutable storage. Host-visible buffers stay persistently and coherently mapped for
// their whole life (Buffer::mappedData); every buffer also allows glNamedBufferSubData so Device::writeBuffer
// works whatever the memory location.
#include "DeviceGL.h"
#include "facet/rhi/Resources.h"

namespace facet::rhi::gl {

class BufferGL final : public Buffer {
public:
    static Result<Ref<Buffer>> create(DeviceGL& device, const BufferDesc& desc, const void* initialData);
    ~BufferGL() override;
    GLuint name() const { return m_name; }

    BufferGL(DeviceGL& device, const BufferDesc& desc, GLuint name);

private:
    GLuint m_name;
};

}  // namespace facet::rhi::gl
