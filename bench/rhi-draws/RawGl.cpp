// The GL floor: the leanest correct frame in raw GL 4.5 on the same driver objects the RHI made (its
// program and VAO, its blocks' UBO ranges and textures, its target): per draw glBindBufferRange +
// glBindTextureUnit + a draw call, the sampler bound once, then a fence and a wait for it.
#include <chrono>

#include "DrawScene.h"
#include "gl/BufferGL.h"
#include "gl/DeviceGL.h"
#include "gl/ParameterBlockGL.h"
#include "gl/PipelineGL.h"
#include "gl/TextureGL.h"

namespace facet::bench {

using namespace rhi;
using Clock = std::chrono::steady_clock;

namespace {

struct RawGlBinding {
    GLuint ubo;
    GLintptr offset;
    GLsizeiptr size;
    GLuint texture;
};

struct RawGlState {
    gl::DeviceGL* device = nullptr;
    GLuint framebuffer = 0;
    GLuint program = 0, vao = 0, sampler = 0;
    std::vector<RawGlBinding> bindings;

    ~RawGlState() {
        if (!device) return;
        device->makeCurrent();
        device->gl().DeleteFramebuffers(1, &framebuffer);
    }
};

Result<FrameTime> rawFrame(RawGlState& s, uint32_t draws) {
    const gl::GlFunctions& gl = s.device->gl();
    FrameTime time;
    Clock::time_point start = Clock::now();
    s.device->makeCurrent();
    gl.BindFramebuffer(GL_FRAMEBUFFER, s.framebuffer);
    gl.ViewportIndexedf(0, 0, 0, float(kTargetSize), float(kTargetSize));
    gl.Disable(GL_SCISSOR_TEST);
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_CULL_FACE);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    const float clear[4] = {0, 0, 0, 1};
    gl.ClearNamedFramebufferfv(s.framebuffer, GL_COLOR, 0, clear);
    gl.UseProgram(s.program);
    gl.BindVertexArray(s.vao);
    gl.BindSampler(0, s.sampler);
    for (uint32_t i = 0; i < draws; ++i) {
        const RawGlBinding& b = s.bindings[i % kPrebuiltBlocks];
        gl.BindBufferRange(GL_UNIFORM_BUFFER, 0, b.ubo, b.offset, b.size);
        gl.BindTextureUnit(0, b.texture);
        gl.DrawArraysInstancedBaseInstance(GL_TRIANGLES, 0, 3, 1, 0);
    }
    Clock::time_point recorded = Clock::now();
    GLsync fence = gl.FenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    GLenum waited = gl.ClientWaitSync(fence, GL_SYNC_FLUSH_COMMANDS_BIT, ~GLuint64(0));
    gl.DeleteSync(fence);
    if (waited == GL_WAIT_FAILED) return makeError("raw gl: glClientWaitSync failed");
    time.encodeUs = std::chrono::duration<double, std::micro>(recorded - start).count();
    time.submitUs = std::chrono::duration<double, std::micro>(Clock::now() - recorded).count();
    return time;
}

}  // namespace

Result<Mode> rawGlMode(Device& device, DrawScene& scene) {
    if (!isGl(device.backend())) return makeError("raw gl: not a GL device");
    FACET_TRY(device.waitIdle());
    auto state = std::make_shared<RawGlState>();
    state->device = static_cast<gl::DeviceGL*>(&device);
    state->device->makeCurrent();
    const gl::GlFunctions& gl = state->device->gl();
    gl.CreateFramebuffers(1, &state->framebuffer);
    gl.NamedFramebufferTexture(state->framebuffer, GL_COLOR_ATTACHMENT0,
                               static_cast<gl::TextureGL&>(*scene.target).name(), 0);
    auto& pipeline = static_cast<gl::PipelineGL&>(*scene.pipeline);
    state->program = pipeline.programName();
    state->vao = pipeline.vao();
    state->sampler = static_cast<gl::SamplerGL&>(*scene.sampler).name();
    for (const Ref<ParameterBlock>& block : scene.blocks) {
        auto& b = static_cast<gl::ParameterBlockGL&>(*block);
        state->bindings.push_back({b.uniformBuffers().names[0], b.uniformBuffers().offsets[0],
                                   b.uniformBuffers().sizes[0], b.textures()[0]});
    }
    return Mode{"raw gl (floor)", [state](uint32_t draws) { return rawFrame(*state, draws); }};
}

}  // namespace facet::bench
