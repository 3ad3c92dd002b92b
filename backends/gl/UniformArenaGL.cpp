#include "UniformArenaGL.h"

#include <algorithm>
#include <bit>
#include <string>

namespace facet::rhi::gl {

UniformArenaGL::UniformArenaGL(const GlFunctions& gl, uint32_t alignment)
    : m_gl(gl), m_minClassSize(std::max<uint32_t>(std::bit_ceil(std::max<uint32_t>(alignment, 1)), 16)) {}

UniformArenaGL::~UniformArenaGL() {
    for (const Page& page : m_pages) m_gl.DeleteBuffers(1, &page.buffer);  // deleting unmaps
}

Result<UniformArenaGL::Slot> UniformArenaGL::allocate(uint32_t size) {
    const uint32_t classSize = std::max(m_minClassSize, std::bit_ceil(size));
    const auto classIndex = uint8_t(std::countr_zero(classSize));
    if (m_classes.size() <= classIndex) m_classes.resize(classIndex + 1);
    SizeClass& c = m_classes[classIndex];
    if (!c.free.empty()) {
        Slot slot = c.free.back();
        c.free.pop_back();
        return slot;
    }
    if (!c.page || c.pageUsed + classSize > c.pageSize) {
        // Slot offsets are multiples of the class size, itself a multiple of the binding alignment.
        const uint32_t pageSize = std::max(kMinPageSize, classSize);
        const GLbitfield flags = GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
        GLuint buffer = 0;
        m_gl.CreateBuffers(1, &buffer);
        m_gl.NamedBufferStorage(buffer, pageSize, nullptr, flags);
        auto* data = static_cast<uint8_t*>(m_gl.MapNamedBufferRange(buffer, 0, pageSize, flags));
        if (!data) {
            m_gl.DeleteBuffers(1, &buffer);
            return makeError("uniform data: could not map a " + std::to_string(pageSize) + "-byte buffer");
        }
        m_pages.push_back({buffer, data});
        c.page = buffer;
        c.pageData = data;
        c.pageUsed = 0;
        c.pageSize = pageSize;
    }
    Slot slot{c.page, c.pageUsed, classIndex, c.pageData + c.pageUsed};
    c.pageUsed += classSize;
    return slot;
}

void UniformArenaGL::release(const Slot& slot) {
    if (slot.buffer) m_classes[slot.sizeClass].free.push_back(slot);
}

}  // namespace facet::rhi::gl
