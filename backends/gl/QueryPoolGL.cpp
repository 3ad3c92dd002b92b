#include "QueryPoolGL.h"

#include <algorithm>
#include <string>

namespace facet::rhi::gl {

QueryPoolGL::QueryPoolGL(DeviceGL& device, uint32_t count)
    : QueryPool(device, count), m_queries(count), m_written(count, 0) {
    device.gl().CreateQueries(GL_TIMESTAMP, GLsizei(count), m_queries.data());
}

QueryPoolGL::~QueryPoolGL() {
    auto& device = static_cast<DeviceGL&>(this->device());
    device.makeCurrent();
    device.gl().DeleteQueries(GLsizei(m_queries.size()), m_queries.data());
}

void QueryPoolGL::write(uint32_t index) {
    static_cast<DeviceGL&>(device()).gl().QueryCounter(m_queries[index], GL_TIMESTAMP);
    m_written[index] = 1;
}

Status QueryPoolGL::read(uint32_t first, uint32_t count, uint64_t* out) {
    const GlFunctions& gl = static_cast<DeviceGL&>(device()).gl();
    for (uint32_t i = 0; i < count; ++i) {
        if (!m_written[first + i]) {
            // As on Vulkan: the read fails and still makes the whole range writable again.
            std::fill(m_written.begin() + first, m_written.begin() + first + count, 0);
            return makeError("readTimestamps: slot " + std::to_string(first + i) +
                             " holds no timestamp (no submitted command list wrote it since it was last read)");
        }
    }
    for (uint32_t i = 0; i < count; ++i) {
        GLuint64 value = 0;
        gl.GetQueryObjectui64v(m_queries[first + i], GL_QUERY_RESULT, &value);  // GL_TIMESTAMP counts ns
        out[i] = value;
        m_written[first + i] = 0;  // writable again, as on Vulkan after a read
    }
    return {};
}

}  // namespace facet::rhi::gl
