// THROWAWAY per-draw benchmark for the Vulkan backend: RHI path vs raw Vulkan on the same VkDevice, same
// pipeline, same descriptor sets. 256x256 target, one UBO + one texture per draw, N draws per frame, frame =
// record + submit + wait. Run with the GLIBC_TUNABLES of docs/platform.md.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "facet/glslang/GlslToSpirv.h"
#include "facet/rhi/Rhi.h"
#include "vulkan/DeviceVk.h"
#include "vulkan/ParameterBlockVk.h"
#include "vulkan/PipelineVk.h"
#include "vulkan/TextureVk.h"

using namespace facet;
using namespace facet::rhi;
using Clock = std::chrono::steady_clock;

template <class T>
static T must(Result<T> r) {
    if (!r.ok()) { std::printf("FATAL %s\n", r.message().c_str()); std::exit(1); }
    return std::move(r).value();
}
static void mustOk(Status s) {
    if (!s.ok()) { std::printf("FATAL %s\n", s.message().c_str()); std::exit(1); }
}

static const char* kVs = R"(#version 450
layout(set=0, binding=0) uniform P { vec4 offset; vec4 color; } p;
void main() {
  vec2 v[3] = vec2[](vec2(0,0), vec2(0.05,0), vec2(0,0.05));
  gl_Position = vec4(v[gl_VertexIndex] + p.offset.xy, 0.5, 1.0);
})";
static const char* kFs = R"(#version 450
layout(set=0, binding=0) uniform P { vec4 offset; vec4 color; } p;
layout(set=0, binding=1) uniform sampler2D tex;
layout(location=0) out vec4 color;
void main() { color = p.color * texture(tex, vec2(0.5)); })";

int main(int argc, char** argv) {
    const int draws = argc > 1 ? std::atoi(argv[1]) : 10000;
    const int frames = argc > 2 ? std::atoi(argv[2]) : 20;
    const int blockCount = 100;
    DeviceDesc desc;
    desc.validation = false;
    auto device = must(createDevice(desc));
    Device& d = *device;
    auto& dvk = static_cast<vk::DeviceVk&>(d);

    TextureDesc td; td.width = td.height = 256; td.usage = TextureUsage::RenderTarget | TextureUsage::CopySource;
    auto rt = must(d.createTexture(td));
    TextureDesc sd; sd.width = sd.height = 4; sd.usage = TextureUsage::Sampled;
    auto tex = must(d.createTexture(sd));
    std::vector<uint8_t> white(64, 255);
    mustOk(d.writeTexture(tex, 0, 0, white.data(), white.size()));
    auto sampler = must(d.createSampler(SamplerDesc{}));
    auto layout = must(d.createBlockLayout(BlockLayoutBuilder("P", 32).combined("tex").build()));
    std::vector<Ref<ParameterBlock>> blocks;
    for (int i = 0; i < blockCount; ++i) {
        auto b = must(d.createParameterBlock(layout));
        float data[8] = {-1.0f + 1.9f * float(i % 10) / 10, -1.0f + 1.9f * float(i / 10) / 10, 0, 0, 1, float(i) / blockCount, 0, 1};
        mustOk(b->setUniformBytes(0, data, sizeof data));
        mustOk(b->setCombined(0, tex, sampler));
        mustOk(b->commit());
        blocks.push_back(b);
    }
    ProgramDesc pd;
    pd.stages.push_back({ShaderStage::Vertex, must(glsl::compileGlslToSpirv(glsl::Stage::Vertex, kVs)), "", "main"});
    pd.stages.push_back({ShaderStage::Fragment, must(glsl::compileGlslToSpirv(glsl::Stage::Fragment, kFs)), "", "main"});
    pd.blocks = {layout};
    GraphicsPipelineDesc gp; gp.program = must(d.createProgram(pd));
    auto pipeline = must(d.createGraphicsPipeline(gp));

    auto rhiFrame = [&](double& recordUs) {
        auto t0 = Clock::now();
        auto enc = d.createCommandEncoder();
        RenderPassDesc pass; ColorAttachment c; c.texture = rt; pass.colors.push_back(c);
        enc->beginRenderPass(pass);
        enc->setPipeline(pipeline);
        for (int i = 0; i < draws; ++i) {
            enc->setBlock(0, blocks[i % blockCount]);
            enc->draw(3);
        }
        enc->endRenderPass();
        auto list = must(enc->finish());
        recordUs = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
        mustOk(d.wait(must(d.submit(list))));
    };

    // Raw Vulkan: the leanest correct recording of the same work.
    VkDevice vkd = dvk.vkDevice();
    auto& pvk = static_cast<vk::PipelineVk&>(*pipeline);
    auto& rtvk = static_cast<vk::TextureVk&>(*rt);
    std::vector<VkDescriptorSet> sets;
    for (auto& b : blocks) sets.push_back(static_cast<vk::ParameterBlockVk&>(*b).descriptorSet());
    VkCommandPool pool; VkCommandBuffer cmd; VkFence fence;
    VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pci.queueFamilyIndex = dvk.queueFamily();
    vkCreateCommandPool(vkd, &pci, nullptr, &pool);
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = pool; ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY; ai.commandBufferCount = 1;
    vkAllocateCommandBuffers(vkd, &ai, &cmd);
    VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    vkCreateFence(vkd, &fci, nullptr, &fence);
    auto rawFrame = [&](double& recordUs) {
        auto t0 = Clock::now();
        VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        vkBeginCommandBuffer(cmd, &bi);
        VkImageMemoryBarrier2 b = rtvk.barrier(0, 0, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
        VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO}; dep.imageMemoryBarrierCount = 1; dep.pImageMemoryBarriers = &b;
        vkCmdPipelineBarrier2(cmd, &dep);
        VkRenderingAttachmentInfo att{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        att.imageView = rtvk.attachmentView(0, 0); att.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        att.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR; att.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO}; ri.renderArea = {{0, 0}, {256, 256}}; ri.layerCount = 1;
        ri.colorAttachmentCount = 1; ri.pColorAttachments = &att;
        vkCmdBeginRendering(cmd, &ri);
        VkViewport vp{0, 0, 256, 256, 0, 1}; VkRect2D sc{{0, 0}, {256, 256}};
        vkCmdSetViewport(cmd, 0, 1, &vp); vkCmdSetScissor(cmd, 0, 1, &sc);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pvk.handle());
        for (int i = 0; i < draws; ++i) {
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pvk.layout(), 0, 1, &sets[i % blockCount], 0, nullptr);
            vkCmdDraw(cmd, 3, 1, 0, 0);
        }
        vkCmdEndRendering(cmd);
        b = rtvk.barrier(0, 0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, rtvk.restingLayout());
        vkCmdPipelineBarrier2(cmd, &dep);
        vkEndCommandBuffer(cmd);
        recordUs = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
        VkCommandBufferSubmitInfo cs{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO}; cs.commandBuffer = cmd;
        VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2}; si.commandBufferInfoCount = 1; si.pCommandBufferInfos = &cs;
        vkQueueSubmit2(dvk.queue(), 1, &si, fence);
        vkWaitForFences(vkd, 1, &fence, VK_TRUE, UINT64_MAX);
        vkResetFences(vkd, 1, &fence);
    };

    auto measure = [&](auto&& frame, double& frameMedian, double& recordMedian) {
        std::vector<double> f, r;
        double rec = 0;
        frame(rec);  // warm-up: first draw JITs the shaders
        for (int i = 0; i < frames; ++i) {
            auto t0 = Clock::now();
            frame(rec);
            f.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / draws);
            r.push_back(rec / draws);
        }
        std::sort(f.begin(), f.end());
        std::sort(r.begin(), r.end());
        frameMedian = f[f.size() / 2];
        recordMedian = r[r.size() / 2];
    };
    const int rounds = argc > 3 ? std::atoi(argv[3]) : 3;
    std::vector<double> ratios;
    for (int round = 0; round < rounds; ++round) {
        double rf, rr, vf, vr;
        measure(rawFrame, vf, vr);
        measure(rhiFrame, rf, rr);
        std::printf("round %d: raw vulkan %.3f us/draw (record %.3f) | rhi %.3f us/draw (record %.3f) | ratio %.3f\n",
                    round, vf, vr, rf, rr, rf / vf);
        ratios.push_back(rf / vf);
    }
    std::sort(ratios.begin(), ratios.end());
    std::printf("median ratio rhi/raw over %d rounds: %.3f\n", rounds, ratios[ratios.size() / 2]);
    vkDestroyFence(vkd, fence, nullptr);
    vkDestroyCommandPool(vkd, pool, nullptr);
    return 0;
}
