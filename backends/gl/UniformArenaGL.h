#pragma once
// Storage for the uniform data of parameter blocks: slots carved out of a few large, persistently and
// coherently mapped GL buffers. Why not one GL buffer per block: llvmpipe's per-draw cost grows with the number
// of distinct buffers a frame binds (measured: about +10% per draw with one UBO per block against ranges of
// one buffer), and with one shared buffer glNamedBufferSubData would wait for in-flight work reading *other*
// blocks. A mapped slot is written with memcpy at commit; the neutral commit() already refuses while work
// that reads this block is in flight, so nothing the GPU may read is overwritten.
#include <cstdint>
#include <vector>

#include "GlFunctions.h"
#include "facet/common/Result.h"

namespace facet::rhi::gl {

class UniformArenaGL {
public:
    struct Slot {
        GLuint buffer = 0;
        uint32_t offset = 0;
        uint8_t sizeClass = 0;
        uint8_t* data = nullptr;  // persistently mapped, coherent
    };

    /// alignment: GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT (a power of two).
    UniformArenaGL(const GlFunctions& gl, uint32_t alignment);
    ~UniformArenaGL();
    UniformArenaGL(const UniformArenaGL&) = delete;
    UniformArenaGL& operator=(const UniformArenaGL&) = delete;

    /// A slot of at least `size` bytes at an offset aligned for binding as a UBO range.
    Result<Slot> allocate(uint32_t size);
    void release(const Slot& slot);

private:
    struct Page {
        GLuint buffer;
        uint8_t* data;
    };
    // Power-of-two size classes; each has a page it bump-allocates from and a free list of returned slots.
    struct SizeClass {
        std::vector<Slot> free;
        GLuint page = 0;
        uint8_t* pageData = nullptr;
        uint32_t pageUsed = 0, pageSize = 0;
    };
    static constexpr uint32_t kMinPageSize = 256 * 1024;

    const GlFunctions& m_gl;
    uint32_t m_minClassSize;
    std::vector<SizeClass> m_classes;
    std::vector<Page> m_pages;
};

}  // namespace facet::rhi::gl
