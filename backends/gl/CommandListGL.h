#pragma once
// The recorded command stream of the GL backend: a vector of small POD commands (one tagged union each) plus
// the render-pass descriptions they index. No std::function and no per-command heap allocation beyond the
// vectors' growth. The neutral CommandList keeps every object the commands name alive, so raw pointers and GL
// names stay valid for the list's life; the list is immutable once finished and may be replayed many times.
#include <cstdint>
#include <vector>

#include "FramebufferCacheGL.h"
#include "GlFunctions.h"
#include "facet/rhi/CommandEncoder.h"

namespace facet::rhi::gl {

class PipelineGL;
class ParameterBlockGL;
class TextureGL;
class QueryPoolGL;

enum class CmdOp : uint8_t {
    BeginPass,
    EndPass,
    SetViewport,
    SetScissor,
    SetPipeline,
    SetBlock,
    SetVertexBuffer,
    SetIndexBuffer,
    Draw,
    DrawIndexed,
    Dispatch,
    CopyBuffer,
    CopyTextureToBuffer,
    WriteTimestamp,
};

struct CmdViewport {
    float x, y, width, height, minDepth, maxDepth;
};
struct CmdScissor {
    int32_t x, y;
    uint32_t width, height;
};
struct CmdBlock {
    uint32_t index;
    ParameterBlockGL* block;
};
struct CmdVertexBuffer {
    uint32_t slot;
    GLuint buffer;
    uint64_t offset;
};
struct CmdIndexBuffer {
    GLuint buffer;
    GLenum type;
    uint32_t indexSize;
    uint64_t offset;
};
struct CmdDraw {
    uint32_t vertexCount, instanceCount, firstVertex, firstInstance;
};
struct CmdDrawIndexed {
    uint32_t indexCount, instanceCount, firstIndex;
    int32_t vertexOffset;
    uint32_t firstInstance;
};
struct CmdDispatch {
    uint32_t x, y, z;
};
struct CmdCopyBuffer {
    GLuint source, destination;
    uint64_t sourceOffset, destinationOffset, size;
};
struct CmdCopyTexture {
    const TextureGL* texture;
    GLuint buffer;
    uint32_t mipLevel, layer;
    uint64_t offset;
};
struct CmdTimestamp {
    QueryPoolGL* pool;
    uint32_t index;
};

struct Cmd {
    CmdOp op;
    union {
        uint32_t pass;  // BeginPass: index into CommandListGL::passes()
        CmdViewport viewport;
        CmdScissor scissor;
        PipelineGL* pipeline;
        CmdBlock block;
        CmdVertexBuffer vertexBuffer;
        CmdIndexBuffer indexBuffer;
        CmdDraw draw;
        CmdDrawIndexed drawIndexed;
        CmdDispatch dispatch;
        CmdCopyBuffer copyBuffer;
        CmdCopyTexture copyTexture;
        CmdTimestamp timestamp;
    };
};
static_assert(std::is_trivially_copyable_v<Cmd>);

/// Everything beginRenderPass needs at replay: the FBO key (resolved through the cache), size and load ops.
struct PassGL {
    FramebufferKey framebuffer;
    uint32_t width = 0, height = 0;
    LoadOp colorLoad[kMaxColorAttachments] = {};
    bool colorIsUint[kMaxColorAttachments] = {};  // R32Uint clears with glClearNamedFramebufferuiv
    float clearColor[kMaxColorAttachments][4] = {};
    LoadOp depthLoad = LoadOp::Load;
    float clearDepth = 1.0f;
};

class CommandListGL final : public CommandList {
public:
    CommandListGL(Device& device, std::vector<Cmd> commands, std::vector<PassGL> passes)
        : CommandList(device), m_commands(std::move(commands)), m_passes(std::move(passes)) {}
    const std::vector<Cmd>& commands() const { return m_commands; }
    const std::vector<PassGL>& passes() const { return m_passes; }

private:
    std::vector<Cmd> m_commands;
    std::vector<PassGL> m_passes;
};

}  // namespace facet::rhi::gl
