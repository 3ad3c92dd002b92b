#include "BufferGL.h"

namespace facet::rhi::gl {

BufferGL::BufferGL(DeviceGL& device, const BufferDesc& desc, GLuint name) : Buffer(device, desc), m_name(name) {}

Result<Ref<Buffer>> BufferGL::create(DeviceGL& device, const BufferDesc& desc, const void* initialData) {
    const GlFunctions& gl = device.gl();
    device.takeError();
    GLuint name = 0;
    gl.CreateBuffers(1, &name);
    // Host buffers are mapped for reading and writing, like Vulkan's host-visible memory.
    GLbitfield flags = GL_DYNAMIC_STORAGE_BIT;
    const GLbitfield mapFlags = GL_MAP_READ_BIT | GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
    bool host = desc.memory != MemoryLocation::DeviceLocal;
    if (host) flags |= mapFlags;
    gl.NamedBufferStorage(name, GLsizeiptr(desc.size), initialData, flags);
    void* mapped = host ? gl.MapNamedBufferRange(name, 0, GLsizeiptr(desc.size), mapFlags) : nullptr;
    GLenum error = device.takeError();
    if (error != GL_NO_ERROR || (host && !mapped)) {
        gl.DeleteBuffers(1, &name);
        return makeError("createBuffer '" + desc.label + "': " + std::to_string(desc.size) + " bytes: " +
                         (error == GL_OUT_OF_MEMORY
                              ? "out of memory"
                              : "glNamedBufferStorage failed (GL error " + std::to_string(error) + ")"));
    }
    auto buffer = std::make_shared<BufferGL>(device, desc, name);
    buffer->m_mapped = mapped;
    return Ref<Buffer>(std::move(buffer));
}

BufferGL::~BufferGL() {
    auto& device = static_cast<DeviceGL&>(this->device());
    device.makeCurrent();
    // Deleting a mapped buffer unmaps it implicitly.
    device.gl().DeleteBuffers(1, &m_name);
}

}  // namespace facet::rhi::gl
