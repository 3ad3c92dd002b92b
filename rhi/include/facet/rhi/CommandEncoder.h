#pragma once
// Command encoding. A CommandEncoder records render passes, draws, dispatches, copies and timestamps into a
// CommandList, which Device::submit executes. Misuse (a draw outside a pass, a block whose layout is not the
// pipeline's, a missing block, ...) is recorded as an error: the rest of the recording is ignored and
// finish() returns the message. The per-draw path does no allocation beyond keeping objects alive.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "facet/common/Result.h"
#include "facet/rhi/ParameterBlock.h"
#include "facet/rhi/Program.h"
#include "facet/rhi/Resources.h"

namespace facet::rhi {

class Device;

/// Most blocks a program may use (Vulkan's maxBoundDescriptorSets on lavapipe is 8).
constexpr uint32_t kMaxBlocks = 8;
constexpr uint32_t kMaxVertexBuffers = 8;
constexpr uint32_t kMaxColorAttachments = 4;

struct ColorAttachment {
    Ref<Texture> texture;
    uint32_t mipLevel = 0;
    uint32_t layer = 0;  // cube face
    LoadOp load = LoadOp::Clear;
    StoreOp store = StoreOp::Store;
    float clearColor[4] = {0, 0, 0, 0};
};

struct DepthAttachment {
    Ref<Texture> texture;
    LoadOp load = LoadOp::Clear;
    StoreOp store = StoreOp::Store;
    float clearDepth = 1.0f;
};

struct RenderPassDesc {
    std::vector<ColorAttachment> colors;
    std::optional<DepthAttachment> depth;
};

struct Viewport {
    float x = 0, y = 0, width = 0, height = 0, minDepth = 0, maxDepth = 1;
};

/// A finished recording. Keeps every object it references alive; may be submitted more than once.
class CommandList : public DeviceChild {
public:
    virtual ~CommandList() = default;
    /// Blocks bound by this list: submit marks them in use so commit() can refuse to race the GPU.
    const std::vector<Ref<ParameterBlock>>& blocks() const { return m_blocks; }
    /// Fails when a block's resources changed (a commit with another texture, buffer, ...) after recording.
    Status checkBlocksUnchanged() const;
    uint64_t lastSubmitSerial() const { return m_lastSubmitSerial; }
    void setLastSubmitSerial(uint64_t serial) { m_lastSubmitSerial = serial; }

protected:
    explicit CommandList(Device& device) : DeviceChild(device) {}
    std::vector<Ref<ParameterBlock>> m_blocks;
    std::vector<uint64_t> m_blockGenerations;  // each block's resourceGeneration() when recorded
    std::vector<std::shared_ptr<const void>> m_keepAlive;  // pipelines, buffers, textures, query pools
    uint64_t m_lastSubmitSerial = 0;
    friend class CommandEncoder;
};

class CommandEncoder {
public:
    virtual ~CommandEncoder() = default;

    void beginRenderPass(const RenderPassDesc& desc);
    void endRenderPass();
    void setViewport(const Viewport& viewport);
    void setScissor(int32_t x, int32_t y, uint32_t width, uint32_t height);

    /// Graphics or compute pipeline; draws and dispatches use the last one set.
    void setPipeline(const Ref<Pipeline>& pipeline);
    /// Binds a committed block at block index `index` of the current pipeline's program. A handle bind:
    /// nothing is uploaded.
    void setBlock(uint32_t index, const Ref<ParameterBlock>& block);
    void setVertexBuffer(uint32_t slot, const Ref<Buffer>& buffer, uint64_t offset = 0);
    void setIndexBuffer(const Ref<Buffer>& buffer, IndexFormat format, uint64_t offset = 0);

    void draw(uint32_t vertexCount, uint32_t instanceCount = 1, uint32_t firstVertex = 0,
              uint32_t firstInstance = 0);
    void drawIndexed(uint32_t indexCount, uint32_t instanceCount = 1, uint32_t firstIndex = 0,
                     int32_t vertexOffset = 0, uint32_t firstInstance = 0);
    void dispatch(uint32_t groupsX, uint32_t groupsY = 1, uint32_t groupsZ = 1);

    void copyBuffer(const Ref<Buffer>& source, uint64_t sourceOffset, const Ref<Buffer>& destination,
                    uint64_t destinationOffset, uint64_t size);
    /// Copies one mip level of one layer, rows tightly packed, into a buffer.
    void copyTextureToBuffer(const Ref<Texture>& source, uint32_t mipLevel, uint32_t layer,
                             const Ref<Buffer>& destination, uint64_t destinationOffset);
    /// Writes the GPU time (read back in ns) when all earlier commands have completed. A slot is written at
    /// most once between reads: Device::readTimestamps makes the slots it reads writable again.
    void writeTimestamp(const Ref<QueryPool>& pool, uint32_t index);

    /// Ends the recording. Returns the first misuse found, with the call that caused it.
    Result<Ref<CommandList>> finish();

protected:
    explicit CommandEncoder(Device& device);

    // Backend hooks, called only after the neutral checks passed.
    virtual void beginRenderPassImpl(const RenderPassDesc& desc, uint32_t width, uint32_t height) = 0;
    virtual void endRenderPassImpl() = 0;
    virtual void setViewportImpl(const Viewport& viewport) = 0;
    virtual void setScissorImpl(int32_t x, int32_t y, uint32_t width, uint32_t height) = 0;
    virtual void setPipelineImpl(Pipeline& pipeline) = 0;
    virtual void setBlockImpl(uint32_t index, ParameterBlock& block) = 0;
    virtual void setVertexBufferImpl(uint32_t slot, Buffer& buffer, uint64_t offset) = 0;
    virtual void setIndexBufferImpl(Buffer& buffer, IndexFormat format, uint64_t offset) = 0;
    virtual void drawImpl(uint32_t vertexCount, uint32_t instanceCount, uint32_t firstVertex,
                          uint32_t firstInstance) = 0;
    virtual void drawIndexedImpl(uint32_t indexCount, uint32_t instanceCount, uint32_t firstIndex,
                                 int32_t vertexOffset, uint32_t firstInstance) = 0;
    virtual void dispatchImpl(uint32_t x, uint32_t y, uint32_t z) = 0;
    virtual void copyBufferImpl(Buffer& source, uint64_t sourceOffset, Buffer& destination,
                                uint64_t destinationOffset, uint64_t size) = 0;
    virtual void copyTextureToBufferImpl(Texture& source, uint32_t mipLevel, uint32_t layer, Buffer& destination,
                                         uint64_t destinationOffset) = 0;
    virtual void writeTimestampImpl(QueryPool& pool, uint32_t index) = 0;
    /// Produces the backend's CommandList; the neutral part then hands it the kept-alive objects.
    virtual Result<Ref<CommandList>> finishImpl() = 0;

    /// Records a misuse; the first one wins and later commands are ignored.
    void fail(const char* call, std::string message);
    bool failed() const { return m_error.has_value(); }

    Device& m_device;

private:
    bool checkDrawState(const char* call);
    bool checkBlocksForPipeline(const char* call);
    void keepAlive(std::shared_ptr<const void> object) { m_keepAlive.push_back(std::move(object)); }

    std::optional<Error> m_error;
    bool m_finished = false;
    bool m_inRenderPass = false;
    uint32_t m_passWidth = 0, m_passHeight = 0;
    RenderPassDesc m_pass;  // attachment formats, checked against the pipeline at draw time
    Pipeline* m_pipeline = nullptr;
    ParameterBlock* m_blocks[kMaxBlocks] = {};
    uint32_t m_boundBlockMask = 0;
    uint32_t m_boundVertexBufferMask = 0;
    bool m_indexBufferSet = false;
    bool m_blocksNeedCheck = true;  // set when the pipeline or a block changes
    uint64_t m_encoderId;
    std::vector<Ref<ParameterBlock>> m_usedBlocks;
    std::vector<uint64_t> m_usedGenerations;
    std::vector<std::shared_ptr<const void>> m_keepAlive;
};

}  // namespace facet::rhi
