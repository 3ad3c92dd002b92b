// The RHI's ways of issuing the benchmark's draws: prebuilt blocks bound per draw, and a fresh block allocated,
// filled and committed for every draw.
#include <chrono>

#include "DrawScene.h"

namespace facet::bench {

using namespace rhi;
using Clock = std::chrono::steady_clock;

namespace {

double microseconds(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::micro>(b - a).count();
}

RenderPassDesc clearPass(const DrawScene& scene) {
    RenderPassDesc pass;
    ColorAttachment color;
    color.texture = scene.target;
    color.clearColor[3] = 1.0f;
    pass.colors.push_back(color);
    return pass;
}

/// Records a frame whose per-draw block comes from `blockFor`, then submits it and waits.
template <class BlockFor>
Result<FrameTime> runFrame(Device& device, DrawScene& scene, uint32_t draws, BlockFor&& blockFor) {
    FrameTime time;
    Clock::time_point start = Clock::now();
    std::unique_ptr<CommandEncoder> encoder = device.createCommandEncoder();
    encoder->beginRenderPass(clearPass(scene));
    encoder->setPipeline(scene.pipeline);
    for (uint32_t i = 0; i < draws; ++i) {
        Result<Ref<ParameterBlock>> block = blockFor(i);
        if (!block.ok()) return block.error();
        encoder->setBlock(0, block.value());
        encoder->draw(3);
    }
    encoder->endRenderPass();
    Result<Ref<CommandList>> list = encoder->finish();
    if (!list.ok()) return list.error();
    Clock::time_point recorded = Clock::now();
    Result<uint64_t> serial = device.submit(list.value());
    if (!serial.ok()) return serial.error();
    FACET_TRY(device.wait(serial.value()));
    time.encodeUs = microseconds(start, recorded);
    time.submitUs = microseconds(recorded, Clock::now());
    return time;
}

}  // namespace

Mode rhiPrebuiltMode(Device& device, DrawScene& scene) {
    return {"rhi prebuilt blocks", [&device, &scene](uint32_t draws) {
                return runFrame(device, scene, draws, [&scene](uint32_t i) -> Result<Ref<ParameterBlock>> {
                    return scene.blocks[i % kPrebuiltBlocks];
                });
            }};
}

Mode rhiFreshBlockMode(Device& device, DrawScene& scene) {
    return {"rhi fresh block per draw", [&device, &scene](uint32_t draws) {
                return runFrame(device, scene, draws, [&](uint32_t i) -> Result<Ref<ParameterBlock>> {
                    Result<Ref<ParameterBlock>> block = device.createParameterBlock(scene.layout);
                    if (!block.ok()) return block;
                    FACET_TRY(block.value()->setUniform(0, DrawScene::uniformsFor(i)));
                    FACET_TRY(block.value()->setTexture(0, scene.textures[i % 4]));
                    FACET_TRY(block.value()->setSampler(1, scene.sampler));
                    FACET_TRY(block.value()->commit());
                    return block;
                });
            }};
}

}  // namespace facet::bench
