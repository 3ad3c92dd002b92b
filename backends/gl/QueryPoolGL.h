#pragma once
// Timestamp slots as GL_TIMESTAMP query objects, written by glQueryCounter during replay.
#include <vector>

#include "DeviceGL.h"
#include "facet/rhi/Resources.h"

namespace facet::rhi::gl {

class QueryPoolGL final : public QueryPool {
public:
    QueryPoolGL(DeviceGL& device, uint32_t count);
    ~QueryPoolGL() override;

    /// Replay: glQueryCounter into slot `index`.
    void write(uint32_t index);
    /// Device::readTimestamps (after waitIdle): GL_QUERY_RESULT in ns; an unwritten slot is an error.
    Status read(uint32_t first, uint32_t count, uint64_t* out);

private:
    std::vector<GLuint> m_queries;
    std::vector<uint8_t> m_written;  // a query never counted has no result to read
};

}  // namespace facet::rhi::gl
