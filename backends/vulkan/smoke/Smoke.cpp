// THROWAWAY smoke program for the Vulkan backend: run it by hand while developing the backend.
// Not part of the test suite (tests/ is written separately). Build with -DFACET_VK_SMOKE=ON.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "facet/glslang/GlslToSpirv.h"
#include "facet/rhi/Rhi.h"
#include "facet/rhi/Window.h"
#include "vulkan/DescriptorAllocatorVk.h"
#include "vulkan/DeviceVk.h"
#include "vulkan/UniformArenaVk.h"

using namespace facet;
using namespace facet::rhi;

static int g_failures = 0;
#define CHECK(cond, ...)                                      \
    do {                                                      \
        if (!(cond)) {                                        \
            ++g_failures;                                     \
            std::printf("FAIL %s:%d: %s: ", __FILE__, __LINE__, #cond); \
            std::printf(__VA_ARGS__);                         \
            std::printf("\n");                                \
        }                                                     \
    } while (0)
#define MUST(expr)                                                                   \
    ({                                                                               \
        auto r_ = (expr);                                                            \
        if (!r_.ok()) {                                                              \
            std::printf("FATAL %s:%d: %s: %s\n", __FILE__, __LINE__, #expr, r_.message().c_str()); \
            std::exit(1);                                                            \
        }                                                                            \
        std::move(r_).value();                                                       \
    })
#define MUST_OK(expr)                                                                \
    do {                                                                             \
        auto r_ = (expr);                                                            \
        if (!r_.ok()) {                                                              \
            std::printf("FATAL %s:%d: %s: %s\n", __FILE__, __LINE__, #expr, r_.message().c_str()); \
            std::exit(1);                                                            \
        }                                                                            \
    } while (0)

static std::vector<uint32_t> spirv(glsl::Stage stage, const char* src) {
    auto r = glsl::compileGlslToSpirv(stage, src);
    if (!r.ok()) {
        std::printf("shader compile failed: %s\n", r.message().c_str());
        std::exit(1);
    }
    return r.value();
}

static const char* kTriVs = R"(#version 450
layout(location=0) in vec2 pos;
layout(location=1) in vec2 uv;
layout(location=0) out vec2 vUv;
void main() { vUv = uv; gl_Position = vec4(pos, 0.5, 1.0); })";

static const char* kTriFs = R"(#version 450
layout(set=0, binding=0) uniform Params { vec4 tint; vec4 offset; } params;
layout(set=0, binding=1) uniform texture2D tex;
layout(set=0, binding=2) uniform sampler samp;
layout(set=0, binding=3) readonly buffer Extra { vec4 add; } extra;
layout(location=0) in vec2 vUv;
layout(location=0) out vec4 color;
void main() { color = params.tint * texture(sampler2D(tex, samp), vUv) + extra.add + params.offset; })";

static const char* kCs = R"(#version 450
layout(local_size_x=64) in;
layout(set=0, binding=0) uniform Params { uint scale; uint pad0, pad1, pad2; } params;
layout(set=0, binding=1) buffer Out { uint values[]; } outBuf;
layout(set=1, binding=1, rgba8) uniform writeonly image2D img;
void main() {
  uint i = gl_GlobalInvocationID.x;
  outBuf.values[i] = i * params.scale;
  if (i < 16) imageStore(img, ivec2(i, 0), vec4(float(i) / 255.0, 0, 0, 1));
})";

static const char* kPlainVs = R"(#version 450
void main() {
  vec2 p[3] = vec2[](vec2(-1,-1), vec2(3,-1), vec2(-1,3));
  gl_Position = vec4(p[gl_VertexIndex], 0.5, 1.0);
})";
static const char* kCubeFs = R"(#version 450
layout(set=0, binding=0) uniform Params { vec4 dir; } params;
layout(set=0, binding=1) uniform samplerCube cube;
layout(location=0) out vec4 color;
void main() { color = texture(cube, params.dir.xyz); })";
static const char* kSolidFs = R"(#version 450
layout(set=0, binding=0) uniform Params { vec4 color; } params;
layout(location=0) out vec4 color;
void main() { color = params.color; })";

struct Env {
    std::unique_ptr<Device> device;
    int warnings = 0, errors = 0;
};

static Ref<Texture> makeTarget(Device& d, uint32_t w, uint32_t h, Format f = Format::RGBA8Unorm,
                               TextureUsage extra = TextureUsage::None) {
    TextureDesc t;
    t.format = f;
    t.width = w;
    t.height = h;
    t.usage = TextureUsage::RenderTarget | TextureUsage::CopySource | extra;
    t.label = "target";
    return MUST(d.createTexture(t));
}

static void testClear(Device& d) {
    auto rt = makeTarget(d, 8, 4);
    auto enc = d.createCommandEncoder();
    RenderPassDesc pass;
    ColorAttachment c;
    c.texture = rt;
    c.clearColor[0] = 1; c.clearColor[1] = 0.5f; c.clearColor[2] = 0; c.clearColor[3] = 1;
    pass.colors.push_back(c);
    enc->beginRenderPass(pass);
    enc->endRenderPass();
    auto list = MUST(enc->finish());
    uint64_t serial = MUST(d.submit(list));
    MUST_OK(d.wait(serial));
    auto px = MUST(d.readTexture(rt));
    CHECK(px.size() == 8 * 4 * 4, "size %zu", px.size());
    CHECK(px[0] == 255 && (px[1] == 127 || px[1] == 128) && px[2] == 0 && px[3] == 255, "clear %d %d %d %d", px[0],
          px[1], px[2], px[3]);
    // Same list, second submission.
    serial = MUST(d.submit(list));
    serial = MUST(d.submit(list));  // resubmitted while maybe still pending
    MUST_OK(d.wait(serial));
    std::printf("clear: ok\n");
}

static void testTriangleWithBlock(Device& d) {
    const uint32_t W = 32, H = 32;
    auto rt = makeTarget(d, W, H);
    // texture: 2x2 all white except we make it a constant
    TextureDesc td;
    td.width = 2; td.height = 2; td.usage = TextureUsage::Sampled | TextureUsage::CopyDestination; td.label = "tex";
    auto tex = MUST(d.createTexture(td));
    uint8_t texels[16];
    for (int i = 0; i < 4; ++i) { texels[4*i] = 255; texels[4*i+1] = 128; texels[4*i+2] = 0; texels[4*i+3] = 255; }
    MUST_OK(d.writeTexture(tex, 0, 0, texels, sizeof texels));
    auto back = MUST(d.readTexture(tex));
    CHECK(std::memcmp(back.data(), texels, 16) == 0, "texture roundtrip");
    SamplerDesc sd; sd.minFilter = sd.magFilter = Filter::Nearest; sd.maxAnisotropy = 8; sd.label = "samp";
    auto samp = MUST(d.createSampler(sd));
    float add[4] = {0, 0, 0.25f, 0};
    BufferDesc sb; sb.size = 16; sb.usage = BufferUsage::Storage; sb.label = "extra";
    auto extra = MUST(d.createBuffer(sb, add));

    auto layout = MUST(d.createBlockLayout(
        BlockLayoutBuilder("Material", 32).texture("tex").sampler("samp").storageBuffer("extra", false).pair("tex", "samp").build()));
    auto layout2 = MUST(d.createBlockLayout(
        BlockLayoutBuilder("Material", 32).texture("tex").sampler("samp").storageBuffer("extra", false).pair("tex", "samp").build()));
    CHECK(layout == layout2, "layout dedupe");
    auto block = MUST(d.createParameterBlock(layout));
    float tint[4] = {1, 1, 1, 1};
    float offset[4] = {0, 0, 0, 0};
    MUST_OK(block->setUniform(0, tint));
    MUST_OK(block->setUniform(16, offset));
    MUST_OK(block->setTexture("tex", tex));
    MUST_OK(block->setSampler("samp", samp));
    MUST_OK(block->setStorageBuffer("extra", extra));
    MUST_OK(block->commit());

    ProgramDesc pd;
    pd.label = "tri";
    pd.stages.push_back({ShaderStage::Vertex, spirv(glsl::Stage::Vertex, kTriVs), "", "main"});
    pd.stages.push_back({ShaderStage::Fragment, spirv(glsl::Stage::Fragment, kTriFs), "", "main"});
    pd.blocks = {layout};
    auto program = MUST(d.createProgram(pd));
    GraphicsPipelineDesc gp;
    gp.program = program;
    gp.vertexBuffers = {{16, false}};
    gp.attributes = {{0, 0, VertexFormat::Float2, 0}, {1, 0, VertexFormat::Float2, 8}};
    gp.raster.cull = CullMode::Back;
    gp.raster.frontFace = FrontFace::Clockwise;  // in framebuffer coords (y down), this triangle is clockwise
    gp.label = "tri";
    auto pipeline = MUST(d.createGraphicsPipeline(gp));
    float verts[] = {-1, -1, 0, 0, 1, -1, 1, 0, -1, 1, 0, 1};  // lower-left triangle in NDC (row 0 = y -1)
    BufferDesc vb; vb.size = sizeof verts; vb.usage = BufferUsage::Vertex; vb.label = "verts";
    auto vbuf = MUST(d.createBuffer(vb, verts));

    auto record = [&]() {
        auto enc = d.createCommandEncoder();
        RenderPassDesc pass;
        ColorAttachment c; c.texture = rt;
        pass.colors.push_back(c);
        enc->beginRenderPass(pass);
        enc->setPipeline(pipeline);
        enc->setBlock(0, block);
        enc->setVertexBuffer(0, vbuf);
        enc->draw(3);
        enc->endRenderPass();
        return MUST(enc->finish());
    };
    auto list = record();
    MUST_OK(d.wait(MUST(d.submit(list))));
    auto px = MUST(d.readTexture(rt));
    auto at = [&](uint32_t x, uint32_t y) { return &px[(y * W + x) * 4]; };
    // Triangle covers (-1,-1),(1,-1),(-1,1): memory row 0 is y=-1, so the top-left half of memory.
    uint8_t* in = at(2, 2);
    uint8_t* out = at(W - 2, H - 2);
    CHECK(in[0] == 255 && (in[1] == 128 || in[1] == 127) && (in[2] == 64 || in[2] == 63) && in[3] == 255,
          "inside %d %d %d %d", in[0], in[1], in[2], in[3]);
    CHECK(out[0] == 0 && out[1] == 0 && out[2] == 0 && out[3] == 0, "outside %d %d %d %d", out[0], out[1], out[2], out[3]);

    // Uniform-only change + recommit keeps the recorded list valid and visible.
    float offset2[4] = {0, 0, 0.5f, 0};
    MUST_OK(block->setUniform(16, offset2));
    MUST_OK(block->commit());
    MUST_OK(d.wait(MUST(d.submit(list))));
    px = MUST(d.readTexture(rt));
    in = at(2, 2);
    CHECK(in[2] >= 190 && in[2] <= 192, "after uniform change blue=%d", in[2]);

    // Resource change: old list is refused with a message; a new recording works.
    auto extra2 = MUST(d.createBuffer(sb, add));
    MUST_OK(block->setStorageBuffer("extra", extra2));
    MUST_OK(block->commit());
    auto stale = d.submit(list);
    CHECK(!stale.ok(), "stale list was accepted");
    if (!stale.ok()) std::printf("  (expected) %s\n", stale.message().c_str());
    list = record();
    MUST_OK(d.wait(MUST(d.submit(list))));

    // Culling: with CCW front face the same triangle is culled.
    gp.raster.frontFace = FrontFace::CounterClockwise;
    pipeline = MUST(d.createGraphicsPipeline(gp));
    list = record();
    MUST_OK(d.wait(MUST(d.submit(list))));
    px = MUST(d.readTexture(rt));
    in = at(2, 2);
    CHECK(in[3] == 0, "CCW-front + back culling should cull this triangle, alpha %d", in[3]);
    std::printf("triangle+block: ok\n");
}

static void testCompute(Device& d) {
    auto l0 = MUST(d.createBlockLayout(BlockLayoutBuilder("P", 16).storageBuffer("out").build()));
    auto l1 = MUST(d.createBlockLayout(BlockLayoutBuilder("I").storageImage("img").build()));
    auto b0 = MUST(d.createParameterBlock(l0));
    auto b1 = MUST(d.createParameterBlock(l1));
    BufferDesc bd; bd.size = 256 * 4; bd.usage = BufferUsage::Storage | BufferUsage::CopySource; bd.label = "out";
    auto out = MUST(d.createBuffer(bd));
    BufferDesc rb; rb.size = 256 * 4; rb.usage = BufferUsage::CopyDestination; rb.memory = MemoryLocation::HostReadback; rb.label = "rb";
    auto readback = MUST(d.createBuffer(rb));
    TextureDesc td; td.width = 16; td.height = 1; td.usage = TextureUsage::Storage | TextureUsage::CopySource | TextureUsage::Sampled; td.label = "img";
    auto img = MUST(d.createTexture(td));
    uint32_t scale[4] = {3, 0, 0, 0};
    MUST_OK(b0->setUniform(0, scale));
    MUST_OK(b0->setStorageBuffer("out", out));
    MUST_OK(b0->commit());
    MUST_OK(b1->setStorageImage(0, img));
    MUST_OK(b1->commit());
    ProgramDesc pd; pd.label = "cs";
    pd.stages.push_back({ShaderStage::Compute, spirv(glsl::Stage::Compute, kCs), "", "main"});
    pd.blocks = {l0, l1};
    auto program = MUST(d.createProgram(pd));
    ComputePipelineDesc cp; cp.program = program; cp.label = "cs";
    auto pipeline = MUST(d.createComputePipeline(cp));
    auto pool = MUST(d.createQueryPool(4));
    auto enc = d.createCommandEncoder();
    enc->writeTimestamp(pool, 0);
    enc->setPipeline(pipeline);
    enc->setBlock(0, b0);
    enc->setBlock(1, b1);
    enc->dispatch(4);
    enc->writeTimestamp(pool, 1);
    enc->copyBuffer(out, 0, readback, 0, 256 * 4);
    BufferDesc ib; ib.size = 16 * 4; ib.usage = BufferUsage::CopyDestination; ib.memory = MemoryLocation::HostReadback; ib.label = "imgrb";
    auto imgBack = MUST(d.createBuffer(ib));
    enc->copyTextureToBuffer(img, 0, 0, imgBack, 0);
    auto list = MUST(enc->finish());
    MUST_OK(d.wait(MUST(d.submit(list))));
    auto* values = static_cast<const uint32_t*>(readback->mappedData());
    bool good = true;
    for (uint32_t i = 0; i < 256; ++i) good &= values[i] == i * 3;
    CHECK(good, "compute values %u %u", values[1], values[255]);
    auto viaRead = MUST(d.readBuffer(out, 4, 8));
    uint32_t v[2]; std::memcpy(v, viaRead.data(), 8);
    CHECK(v[0] == 3 && v[1] == 6, "readBuffer %u %u", v[0], v[1]);
    auto* ip = static_cast<const uint8_t*>(imgBack->mappedData());
    CHECK(ip[4 * 5] == 5 && ip[4 * 5 + 3] == 255, "storage image %d %d", ip[20], ip[23]);
    auto imgPx = MUST(d.readTexture(img));
    CHECK(imgPx[4 * 7] == 7, "storage image readTexture %d", imgPx[28]);
    auto ts = MUST(d.readTimestamps(pool, 0, 2));
    CHECK(ts[1] >= ts[0] && ts[0] > 0, "timestamps %llu %llu", (unsigned long long)ts[0], (unsigned long long)ts[1]);
    std::printf("compute: ok (dispatch %.1f us)\n", (ts[1] - ts[0]) / 1000.0);
    // Reading again: slots were reset, so it is an error now.
    auto again = d.readTimestamps(pool, 0, 2);
    CHECK(!again.ok(), "reading reset slots should fail");
    // The list can be resubmitted (slots were reset by the read).
    MUST_OK(d.wait(MUST(d.submit(list))));
    ts = MUST(d.readTimestamps(pool, 0, 2));
}

static void testCubeAndDepth(Device& d) {
    TextureDesc cd; cd.type = TextureType::TextureCube; cd.width = cd.height = 8; cd.mipLevels = 2;
    cd.usage = TextureUsage::Sampled | TextureUsage::RenderTarget | TextureUsage::CopySource; cd.label = "cube";
    auto cube = MUST(d.createTexture(cd));
    // Clear each face to a different colour through render passes, and write mip 1 of face 2 by upload.
    auto enc = d.createCommandEncoder();
    for (uint32_t face = 0; face < 6; ++face) {
        RenderPassDesc pass; ColorAttachment c; c.texture = cube; c.layer = face;
        c.clearColor[0] = face / 5.0f; c.clearColor[3] = 1;
        pass.colors.push_back(c);
        enc->beginRenderPass(pass);
        enc->endRenderPass();
    }
    MUST_OK(d.wait(MUST(d.submit(MUST(enc->finish())))));
    std::vector<uint8_t> mip1(4 * 4 * 4, 200);
    MUST_OK(d.writeTexture(cube, 1, 2, mip1.data(), mip1.size()));
    auto f3 = MUST(d.readTexture(cube, 0, 3));
    CHECK(f3[0] == 153 || f3[0] == 152, "face 3 red %d", f3[0]);
    auto m1 = MUST(d.readTexture(cube, 1, 2));
    CHECK(m1[5] == 200, "mip1 %d", m1[5]);

    auto layout = MUST(d.createBlockLayout(BlockLayoutBuilder("C", 16).combined("cube", TextureType::TextureCube).build()));
    auto block = MUST(d.createParameterBlock(layout));
    float dir[4] = {-1, 0, 0, 0};  // -X = face 1
    MUST_OK(block->setUniform(0, dir));
    SamplerDesc sd; sd.minFilter = sd.magFilter = sd.mipFilter = Filter::Nearest; sd.maxLod = 0;
    MUST_OK(block->setCombined(0, cube, MUST(d.createSampler(sd))));
    MUST_OK(block->commit());
    ProgramDesc pd; pd.label = "cube";
    pd.stages.push_back({ShaderStage::Vertex, spirv(glsl::Stage::Vertex, kPlainVs), "", "main"});
    pd.stages.push_back({ShaderStage::Fragment, spirv(glsl::Stage::Fragment, kCubeFs), "", "main"});
    pd.blocks = {layout};
    GraphicsPipelineDesc gp; gp.program = MUST(d.createProgram(pd)); gp.label = "cube";
    gp.depthFormat = Format::Depth32Float; gp.depth.testEnable = true; gp.depth.writeEnable = true;
    gp.depth.compare = CompareOp::Less;
    auto pipeline = MUST(d.createGraphicsPipeline(gp));
    auto rt = makeTarget(d, 4, 4);
    TextureDesc dd; dd.format = Format::Depth32Float; dd.width = dd.height = 4;
    dd.usage = TextureUsage::RenderTarget | TextureUsage::Sampled; dd.label = "depth";
    auto depth = MUST(d.createTexture(dd));
    enc = d.createCommandEncoder();
    RenderPassDesc pass; ColorAttachment c; c.texture = rt; pass.colors.push_back(c);
    DepthAttachment da; da.texture = depth; da.clearDepth = 1.0f; pass.depth = da;
    enc->beginRenderPass(pass);
    enc->setPipeline(pipeline);
    enc->setBlock(0, block);
    enc->draw(3);
    enc->endRenderPass();
    MUST_OK(d.wait(MUST(d.submit(MUST(enc->finish())))));
    auto px = MUST(d.readTexture(rt));
    CHECK(px[0] == 51 || px[0] == 50, "cube sample red %d", px[0]);
    auto dpx = MUST(d.readTexture(depth));
    float z; std::memcpy(&z, dpx.data(), 4);
    CHECK(std::fabs(z - 0.5f) < 1e-6, "depth %f", z);
    std::printf("cube+depth: ok\n");
}

static void testErrors(Device& d) {
    ProgramDesc pd; pd.label = "bad";
    pd.stages.push_back({ShaderStage::Vertex, {1, 2, 3, 4, 5, 6}, "", "main"});
    auto r = d.createProgram(pd);
    CHECK(!r.ok(), "garbage accepted");
    std::printf("  (expected) %s\n", r.message().c_str());
    auto words = spirv(glsl::Stage::Vertex, kPlainVs);
    pd.stages[0].spirv = words;
    pd.stages[0].entryPoint = "nope";
    r = d.createProgram(pd);
    CHECK(!r.ok(), "bad entry accepted");
    std::printf("  (expected) %s\n", r.message().c_str());
    pd.stages[0].entryPoint = "main";
    words[words.size() / 2] ^= 0x00ff00ffu;  // corrupt in the middle
    pd.stages[0].spirv = words;
    r = d.createProgram(pd);
    std::printf("  corrupted module: %s\n", r.ok() ? "accepted (?)" : r.message().c_str());
    words.resize(words.size() - 3);
    pd.stages[0].spirv = words;
    r = d.createProgram(pd);
    CHECK(!r.ok(), "truncated accepted");
    std::printf("  (expected) %s\n", r.message().c_str());
    TextureDesc td; td.format = Format::RGBA8Srgb; td.usage = TextureUsage::Sampled | TextureUsage::RenderTarget;
    auto t = d.createTexture(td);
    CHECK(t.ok(), "srgb rt %s", t.message().c_str());
}


static const char* kInstVs = R"(#version 450
layout(location=0) in vec2 pos;
layout(location=1) in vec2 instOffset;
void main() { gl_Position = vec4(pos + instOffset, 0.5, 1.0); })";
static const char* kShadowFs = R"(#version 450
layout(set=0, binding=1) uniform texture2D depthTex;
layout(set=0, binding=2) uniform sampler shadowSamp;
layout(location=0) out vec4 color;
void main() {
  float lit = texture(sampler2DShadow(depthTex, shadowSamp), vec3(0.5, 0.5, 0.25));
  float unlit = texture(sampler2DShadow(depthTex, shadowSamp), vec3(0.5, 0.5, 0.75));
  color = vec4(lit, unlit, 0, 1);
})";

static void testFormatsAndMips(Device& d) {
    struct Case { Format f; float clear[4]; std::vector<uint8_t> expect; };
    auto bytes = [](auto v) { std::vector<uint8_t> b(sizeof v); std::memcpy(b.data(), &v, sizeof v); return b; };
    struct F4 { float v[4]; };
    struct H4 { uint16_t v[4]; };
    std::vector<Case> cases = {
        {Format::RGBA8Unorm, {1, 0, 0, 1}, {255, 0, 0, 255}},
        {Format::RGBA8Srgb, {0.5f, 0, 1, 1}, {188, 0, 255, 255}},
        {Format::RGBA16Float, {1, 2, 0, 1}, bytes(H4{{0x3C00, 0x4000, 0, 0x3C00}})},
        {Format::RGBA32Float, {0.25f, 2, -1, 1}, bytes(F4{{0.25f, 2, -1, 1}})},
        {Format::R32Float, {3.5f, 0, 0, 0}, bytes(3.5f)},
        {Format::R32Uint, {7, 0, 0, 0}, bytes(uint32_t(7))},
    };
    for (const Case& c : cases) {
        TextureDesc t; t.format = c.f; t.width = 8; t.height = 8; t.mipLevels = 3;
        t.usage = TextureUsage::RenderTarget | TextureUsage::CopySource | TextureUsage::Sampled; t.label = std::string(formatName(c.f));
        auto rt = MUST(d.createTexture(t));
        auto enc = d.createCommandEncoder();
        RenderPassDesc pass; ColorAttachment a; a.texture = rt; a.mipLevel = 1;
        std::memcpy(a.clearColor, c.clear, sizeof a.clearColor);
        pass.colors.push_back(a);
        enc->beginRenderPass(pass);
        enc->endRenderPass();
        MUST_OK(d.wait(MUST(d.submit(MUST(enc->finish())))));
        auto px = MUST(d.readTexture(rt, 1));
        CHECK(px.size() == 16 * c.expect.size(), "%s size %zu", t.label.c_str(), px.size());
        bool same = std::memcmp(px.data() + 15 * c.expect.size(), c.expect.data(), c.expect.size()) == 0;
        CHECK(same, "%s clear bytes %d %d %d %d", t.label.c_str(), px[0], px[1], px[2], px[3]);
    }
    std::printf("formats+mips: ok\n");
}

static void testIndexedInstancedBlend(Device& d) {
    const uint32_t W = 16, H = 16;
    auto rt = makeTarget(d, W, H);
    auto layout = MUST(d.createBlockLayout(BlockLayoutBuilder("Solid", 16).build()));
    auto block = MUST(d.createParameterBlock(layout));
    float color[4] = {0.25f, 0, 0, 0.25f};
    MUST_OK(block->setUniform(0, color));
    MUST_OK(block->commit());
    ProgramDesc pd; pd.label = "inst";
    pd.stages.push_back({ShaderStage::Vertex, spirv(glsl::Stage::Vertex, kInstVs), "", "main"});
    pd.stages.push_back({ShaderStage::Fragment, spirv(glsl::Stage::Fragment, kSolidFs), "", "main"});
    pd.blocks = {layout};
    GraphicsPipelineDesc gp; gp.program = MUST(d.createProgram(pd)); gp.label = "inst";
    gp.vertexBuffers = {{8, false}, {8, true}};
    gp.attributes = {{0, 0, VertexFormat::Float2, 0}, {1, 1, VertexFormat::Float2, 0}};
    BlendDesc add; add.enable = true; add.srcColor = add.dstColor = BlendFactor::One;
    add.srcAlpha = add.dstAlpha = BlendFactor::One;
    gp.blend = {add};
    auto pipeline = MUST(d.createGraphicsPipeline(gp));
    float quad[] = {-1, -1, 1, -1, 1, 1, -1, 1};
    uint16_t idx[] = {0, 1, 2, 0, 2, 3};
    float inst[] = {0, 0, 0, 0, 0, 0};  // three instances at the same place: colour x3
    BufferDesc vb; vb.usage = BufferUsage::Vertex; vb.size = sizeof quad; vb.label = "quad";
    auto vq = MUST(d.createBuffer(vb, quad));
    vb.size = sizeof inst; vb.memory = MemoryLocation::HostUpload;
    auto vi = MUST(d.createBuffer(vb, inst));
    BufferDesc ib; ib.usage = BufferUsage::Index; ib.size = sizeof idx; ib.label = "idx";
    auto ibuf = MUST(d.createBuffer(ib, idx));
    auto enc = d.createCommandEncoder();
    RenderPassDesc pass; ColorAttachment a; a.texture = rt; pass.colors.push_back(a);
    enc->beginRenderPass(pass);
    enc->setViewport({0, 0, float(W) / 2, float(H), 0, 1});  // left half only
    enc->setScissor(0, 0, W, H / 2);                          // and top half of memory only
    enc->setPipeline(pipeline);
    enc->setBlock(0, block);
    enc->setVertexBuffer(0, vq);
    enc->setVertexBuffer(1, vi);
    enc->setIndexBuffer(ibuf, IndexFormat::Uint16);
    enc->drawIndexed(6, 3);
    enc->endRenderPass();
    MUST_OK(d.wait(MUST(d.submit(MUST(enc->finish())))));
    auto px = MUST(d.readTexture(rt));
    auto at = [&](uint32_t x, uint32_t y) { return &px[(y * W + x) * 4]; };
    CHECK(at(2, 2)[0] == 191 || at(2, 2)[0] == 192, "blended red %d", at(2, 2)[0]);
    CHECK(at(12, 2)[0] == 0 && at(2, 12)[0] == 0, "viewport/scissor leak %d %d", at(12, 2)[0], at(2, 12)[0]);
    std::printf("indexed+instanced+blend+viewport: ok\n");
}

static void testShadowCompare(Device& d) {
    TextureDesc dd; dd.format = Format::Depth32Float; dd.width = dd.height = 4;
    dd.usage = TextureUsage::Sampled | TextureUsage::RenderTarget; dd.label = "shadow";
    auto depth = MUST(d.createTexture(dd));
    std::vector<float> half(16, 0.5f);
    MUST_OK(d.writeTexture(depth, 0, 0, half.data(), half.size() * 4));
    auto layout = MUST(d.createBlockLayout(BlockLayoutBuilder("Shadow", 16).texture("depthTex").sampler("shadowSamp", true).build()));
    auto block = MUST(d.createParameterBlock(layout));
    SamplerDesc sd; sd.compareEnable = true; sd.compareOp = CompareOp::LessEqual; sd.minFilter = sd.magFilter = Filter::Nearest;
    sd.addressU = sd.addressV = AddressMode::ClampToBorder; sd.borderColor[3] = 1; sd.borderColor[0] = 1;
    MUST_OK(block->setTexture(0, depth));
    MUST_OK(block->setSampler(1, MUST(d.createSampler(sd))));
    MUST_OK(block->commit());
    ProgramDesc pd; pd.label = "shadow";
    pd.stages.push_back({ShaderStage::Vertex, spirv(glsl::Stage::Vertex, kPlainVs), "", "main"});
    pd.stages.push_back({ShaderStage::Fragment, spirv(glsl::Stage::Fragment, kShadowFs), "", "main"});
    pd.blocks = {layout};
    GraphicsPipelineDesc gp; gp.program = MUST(d.createProgram(pd)); gp.label = "shadow";
    auto pipeline = MUST(d.createGraphicsPipeline(gp));
    auto rt = makeTarget(d, 4, 4);
    auto enc = d.createCommandEncoder();
    RenderPassDesc pass; ColorAttachment a; a.texture = rt; pass.colors.push_back(a);
    enc->beginRenderPass(pass);
    enc->setPipeline(pipeline);
    enc->setBlock(0, block);
    enc->draw(3);
    enc->endRenderPass();
    MUST_OK(d.wait(MUST(d.submit(MUST(enc->finish())))));
    auto px = MUST(d.readTexture(rt));
    CHECK(px[0] == 255 && px[1] == 0, "shadow compare lit %d unlit %d", px[0], px[1]);
    std::printf("shadow compare: ok\n");
}

static void testEncoderMisuse(Device& d) {
    auto rt = makeTarget(d, 4, 4);
    {
        auto enc = d.createCommandEncoder();
        RenderPassDesc pass; ColorAttachment a; a.texture = rt; pass.colors.push_back(a);
        enc->beginRenderPass(pass);
    }  // abandoned mid-recording
    auto enc = d.createCommandEncoder();
    enc->draw(3);
    auto r = enc->finish();
    CHECK(!r.ok(), "misuse accepted");
    std::printf("encoder misuse: ok (%s)\n", r.message().c_str());
}

static void testLeaks(Device& d) {
    int64_t before = d.liveObjectCount();
    BufferDesc bd; bd.size = 256; bd.usage = BufferUsage::Uniform | BufferUsage::Vertex; bd.label = "leak";
    {
        std::vector<Ref<Buffer>> buffers;
        for (int i = 0; i < 10000; ++i) buffers.push_back(MUST(d.createBuffer(bd)));
    }
    CHECK(d.liveObjectCount() == before, "buffers leaked %lld", (long long)(d.liveObjectCount() - before));
    auto layout = MUST(d.createBlockLayout(BlockLayoutBuilder("L", 64).uniformBuffer("ub").build()));
    auto ub = MUST(d.createBuffer(bd));
    auto& dvk = static_cast<vk::DeviceVk&>(d);
    for (int round = 0; round < 3; ++round) {
        std::printf("  round %d: arena %llu bytes in %zu chunks, %zu descriptor pools, %u live sets\n", round,
                    (unsigned long long)dvk.uniformArena().reservedBytes(), dvk.uniformArena().chunkCount(),
                    dvk.descriptorAllocator().poolCount(), dvk.descriptorAllocator().liveSets());
        std::vector<Ref<ParameterBlock>> blocks;
        for (int i = 0; i < 1000; ++i) {
            auto b = MUST(d.createParameterBlock(layout));
            MUST_OK(b->setUniformBuffer(0, ub));
            MUST_OK(b->commit());
            blocks.push_back(b);
        }
    }
    layout.reset();
    ub.reset();
    CHECK(d.liveObjectCount() == before, "blocks leaked %lld", (long long)(d.liveObjectCount() - before));
    std::printf("leaks: ok (live %lld)\n", (long long)d.liveObjectCount());
}

int main(int argc, char** argv) {
    bool window = argc > 1 && std::strcmp(argv[1], "--window") == 0;
    Env env;
    DeviceDesc desc;
    desc.backend = Backend::Vulkan;
    desc.validation = true;
    desc.onMessage = [&](MessageSeverity s, std::string_view m) {
        if (s == MessageSeverity::Info) return;
        (s == MessageSeverity::Error ? env.errors : env.warnings)++;
        std::printf("[%s] %.*s\n", s == MessageSeverity::Error ? "ERROR" : "WARN", int(m.size()), m.data());
    };
    std::optional<Window> win;
    if (window) {
        win.emplace(MUST(Window::open(Backend::Vulkan, 64, 48, "smoke")));
        desc.window = win->handle();
    }
    env.device = MUST(createDevice(desc));
    Device& d = *env.device;
    const DeviceInfo& info = d.info();
    std::printf("%s | %s | %s\n", info.deviceName.c_str(), info.apiVersion.c_str(), info.driverInfo.c_str());
    const DeviceLimits& l = info.limits;
    std::printf("limits: tex %u cube %u ubo %u ssbo %u align %u/%u blocks %u ub %u tex %u sb %u img %u wg %u,%u,%u/%u aniso %.0f ts %d\n",
                l.maxTextureSize2D, l.maxTextureSizeCube, l.maxUniformBufferRange, l.maxStorageBufferRange,
                l.uniformBufferOffsetAlignment, l.storageBufferOffsetAlignment, l.maxBoundBlocks,
                l.maxUniformBufferBindings, l.maxTextureUnits, l.maxStorageBufferBindings, l.maxImageUnits,
                l.maxComputeWorkGroupSize[0], l.maxComputeWorkGroupSize[1], l.maxComputeWorkGroupSize[2],
                l.maxComputeWorkGroupInvocations, l.maxSamplerAnisotropy, int(l.timestamps));
    if (argc > 1 && std::strcmp(argv[1], "--provoke") == 0) {
        // Deliberate misuse through the raw device: the layer must report it through reportMessage.
        VkBufferCreateInfo bad{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
        bad.size = 0;
        bad.usage = VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
        VkBuffer b = VK_NULL_HANDLE;
        vkCreateBuffer(static_cast<vk::DeviceVk&>(d).vkDevice(), &bad, nullptr, &b);
        if (b) vkDestroyBuffer(static_cast<vk::DeviceVk&>(d).vkDevice(), b, nullptr);
        std::printf("provoked: %u errors counted by the device\n", d.messageCount(MessageSeverity::Error));
        return 0;
    }
    testClear(d);
    testTriangleWithBlock(d);
    testCompute(d);
    testCubeAndDepth(d);
    testFormatsAndMips(d);
    testIndexedInstancedBlend(d);
    testShadowCompare(d);
    testEncoderMisuse(d);
    testErrors(d);
    testLeaks(d);
    if (window) {
        auto rt = makeTarget(d, 64, 48, Format::RGBA8Unorm, TextureUsage::None);
        for (int i = 0; i < 5; ++i) MUST_OK(d.present(rt));
        std::printf("present: ok\n");
    }
    std::printf("live objects at end: %lld\n", (long long)d.liveObjectCount());
    env.device.reset();
    std::printf("validation: %d errors, %d warnings; smoke failures: %d\n", env.errors, env.warnings, g_failures);
    return g_failures || env.errors || env.warnings;
}
