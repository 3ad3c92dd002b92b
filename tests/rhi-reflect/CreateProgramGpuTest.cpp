// The bridge (reflect::createProgram, reflect::vertexAttributes) on every backend: a vertex + fragment program
// whose vertex inputs are declared in another order than the host keeps them draws the expected color (so the
// attributes went to the locations reflection gave), a compute program runs with its reflected thread-group
// size, and each misuse is an error that says what is wrong instead of a crash or a wrong program.
#include <cctype>
#include <cstring>
#include <map>
#include <optional>

#include "GpuTest.h"
#include "facet/compiler/Session.h"
#include "facet/rhi/reflect/ReflectedProgram.h"

namespace facet::test {
namespace {

using namespace rhi;
namespace fc = compiler;

// The vertex struct declares uv, color, position; the host buffer holds position, color, uv.
const char* kGraphics = R"(
struct Tint { float4 scale; };
ParameterBlock<Tint> gTint;

struct VertexIn {
    float2 uv : TEXCOORD0;
    float4 color : COLOR;
    float3 position : POSITION;
};
struct VertexOut {
    float4 position : SV_Position;
    float4 color : COLOR;
};

[shader("vertex")]
VertexOut tintVertex(VertexIn input, uint id : SV_VertexID) {
    VertexOut o;
    o.position = float4(input.position, 1.0);
    o.color = input.color * float4(input.uv, 1.0, 1.0) * gTint.scale;
    return o;
}

[shader("fragment")]
float4 tintFragment(VertexOut input) : SV_Target {
    return input.color;
}
)";

const char* kCompute = R"(
RWStructuredBuffer<uint> gOut;

[shader("compute")]
[numthreads(4, 2, 1)]
void fill(uint3 id : SV_DispatchThreadID) {
    gOut[id.y * 4 + id.x] = id.x * 10 + id.y;
}
)";

struct HostVertex {
    float position[3];
    float color[4];
    float uv[2];
};

const std::vector<reflect::HostVertexAttribute> kHostAttributes = {
    {"POSITION", 0, VertexFormat::Float3, uint32_t(offsetof(HostVertex, position))},
    {"COLOR", 0, VertexFormat::Float4, uint32_t(offsetof(HostVertex, color))},
    {"TEXCOORD0", 0, VertexFormat::Float2, uint32_t(offsetof(HostVertex, uv))},
};

fc::Target targetOf(Backend backend) { return backend == Backend::Vulkan ? fc::Target::Spirv : fc::Target::GlslOpenGL; }

class CreateProgramGpuTest : public GpuTest {
protected:
    /// Compiles the entries of `source` for `target` (the device's own when not given).
    const fc::CompiledProgram* compile(const char* source, std::vector<std::string> entries,
                                       std::optional<fc::Target> target = std::nullopt) {
        // Each source is loaded once per session, under a name of its own.
        auto& module = m_modules[source];
        if (!module) {
            auto loaded = m_session.loadModuleFromSource(source == kGraphics ? "graphics.slang" : "compute.slang",
                                                         source);
            EXPECT_TRUE(loaded.ok()) << loaded.message();
            if (!loaded.ok()) return nullptr;
            module = loaded.value();
        }
        fc::ProgramRequest request;
        for (const std::string& name : entries) {
            auto entry = m_session.findEntryPoint(*module, name);
            EXPECT_TRUE(entry.ok()) << entry.message();
            if (!entry.ok()) return nullptr;
            request.entryPoints.push_back(entry.value());
        }
        request.target = target.value_or(targetOf(GetParam()));
        auto compiled = m_session.compileProgram(request);
        EXPECT_TRUE(compiled.ok()) << compiled.message();
        return compiled.ok() ? compiled.value() : nullptr;
    }

    /// createProgram's error message (empty, and a test failure, when it succeeded).
    std::string errorOf(const fc::CompiledProgram& program) {
        auto created = reflect::createProgram(device(), program, "bad");
        EXPECT_FALSE(created.ok());
        return created.ok() ? std::string() : created.message();
    }

    fc::Session m_session;
    std::map<const char*, fc::Module*> m_modules;
};

TEST_P(CreateProgramGpuTest, VertexFragmentProgramDrawsWithReflectedAttributes) {
    const fc::CompiledProgram* compiled = compile(kGraphics, {"tintVertex", "tintFragment"});
    ASSERT_NE(compiled, nullptr);
    auto program = reflect::createProgram(device(), *compiled, "tint");
    FACET_ASSERT_OK(program);
    const reflect::ReflectedProgram& reflected = program.value();
    EXPECT_FALSE(reflected.compute);
    EXPECT_FALSE(reflected.program->isCompute());
    ASSERT_EQ(reflected.blockLayouts.size(), compiled->bindings.blocks.size());
    ASSERT_EQ(reflected.program->blockCount(), reflected.blockLayouts.size());
    const fc::layout::ProgramBlock* tint = compiled->bindings.findBlock("gTint");
    ASSERT_NE(tint, nullptr);
    const uint32_t tintIndex = uint32_t(tint - compiled->bindings.blocks.data());
    EXPECT_EQ(reflected.program->blockLayout(tintIndex), reflected.blockLayouts[tintIndex]);

    // Declaration order, the system value left out.
    ASSERT_EQ(reflected.vertexInputs.size(), 3u);
    EXPECT_EQ(reflected.vertexInputs[0].semantic, "TEXCOORD0");
    EXPECT_EQ(reflected.vertexInputs[0].name, "uv");
    EXPECT_EQ(reflected.vertexInputs[0].location, 0u);
    EXPECT_EQ(reflected.vertexInputs[0].components, 2u);
    EXPECT_EQ(reflected.vertexInputs[1].semantic, "COLOR");
    EXPECT_EQ(reflected.vertexInputs[1].location, 1u);
    EXPECT_EQ(reflected.vertexInputs[2].semantic, "POSITION");
    EXPECT_EQ(reflected.vertexInputs[2].location, 2u);
    EXPECT_EQ(reflected.vertexInputs[2].components, 3u);
    // The emitted code reads them there.
    const std::string& vertexCode = compiled->kernels[0].code;
    EXPECT_NE(vertexCode.find("location = 2) in vec3"), std::string::npos) << vertexCode;

    auto attributes = reflect::vertexAttributes(reflected, kHostAttributes);
    FACET_ASSERT_OK(attributes);
    ASSERT_EQ(attributes.value().size(), 3u);
    EXPECT_EQ(attributes.value()[0].location, 0u);
    EXPECT_EQ(attributes.value()[0].offset, uint32_t(offsetof(HostVertex, uv)));
    EXPECT_EQ(attributes.value()[2].format, VertexFormat::Float3);

    GraphicsPipelineDesc pipelineDesc;
    pipelineDesc.program = reflected.program;
    pipelineDesc.vertexBuffers = {{uint32_t(sizeof(HostVertex)), false}};
    pipelineDesc.attributes = attributes.value();
    pipelineDesc.label = "tint";
    auto pipeline = device().createGraphicsPipeline(pipelineDesc);
    FACET_ASSERT_OK(pipeline);

    // One triangle over the whole target: color (0.2, 0.4, 0.6, 1) times uv (1, 0.5) times scale (1, 1, 1, 1).
    HostVertex vertices[3];
    const float corners[3][2] = {{-1, -1}, {3, -1}, {-1, 3}};
    for (int i = 0; i < 3; ++i)
        vertices[i] = {{corners[i][0], corners[i][1], 0.0f}, {0.2f, 0.4f, 0.6f, 1.0f}, {1.0f, 0.5f}};
    auto vertexBuffer = device().createBuffer(
        {sizeof vertices, BufferUsage::Vertex, MemoryLocation::DeviceLocal, "tint vertices"}, vertices);
    FACET_ASSERT_OK(vertexBuffer);
    auto block = device().createParameterBlock(reflected.blockLayouts[tintIndex]);
    FACET_ASSERT_OK(block);
    const float scale[4] = {1, 1, 1, 1};
    FACET_ASSERT_OK(block.value()->setUniformBytes(0, scale, sizeof scale));
    FACET_ASSERT_OK(block.value()->commit());
    TextureDesc targetDesc;
    targetDesc.width = targetDesc.height = 4;
    targetDesc.usage = TextureUsage::RenderTarget | TextureUsage::CopySource;
    targetDesc.label = "tint target";
    auto target = device().createTexture(targetDesc);
    FACET_ASSERT_OK(target);

    std::unique_ptr<CommandEncoder> encoder = device().createCommandEncoder();
    RenderPassDesc pass;
    ColorAttachment color;
    color.texture = target.value();
    pass.colors.push_back(color);
    encoder->beginRenderPass(pass);
    encoder->setPipeline(pipeline.value());
    encoder->setBlock(tintIndex, block.value());
    encoder->setVertexBuffer(0, vertexBuffer.value());
    encoder->draw(3);
    encoder->endRenderPass();
    auto list = encoder->finish();
    FACET_ASSERT_OK(list);
    FACET_ASSERT_OK(device().submit(list.value()));
    FACET_ASSERT_OK(device().waitIdle());
    auto image = readImage(device(), target.value());
    FACET_ASSERT_OK(image);
    EXPECT_EQ(checkPixel(image.value(), 2, 2, {51, 51, 153, 255}, 2), "");
}

TEST_P(CreateProgramGpuTest, ComputeProgramRunsWithItsThreadGroupSize) {
    const fc::CompiledProgram* compiled = compile(kCompute, {"fill"});
    ASSERT_NE(compiled, nullptr);
    auto program = reflect::createProgram(device(), *compiled);
    FACET_ASSERT_OK(program);
    const reflect::ReflectedProgram& reflected = program.value();
    EXPECT_TRUE(reflected.compute);
    EXPECT_TRUE(reflected.program->isCompute());
    EXPECT_EQ(reflected.threadGroupSize, (std::array<uint32_t, 3>{4, 2, 1}));
    EXPECT_TRUE(reflected.vertexInputs.empty());
    ASSERT_EQ(reflected.blockLayouts.size(), 1u);

    const uint32_t count = reflected.threadGroupSize[0] * reflected.threadGroupSize[1];
    auto out = device().createBuffer({count * 4, BufferUsage::Storage | BufferUsage::CopySource,
                                      MemoryLocation::DeviceLocal, "fill out"});
    FACET_ASSERT_OK(out);
    auto block = device().createParameterBlock(reflected.blockLayouts[0]);
    FACET_ASSERT_OK(block);
    FACET_ASSERT_OK(block.value()->setStorageBuffer(0, out.value()));
    FACET_ASSERT_OK(block.value()->commit());
    auto pipeline = device().createComputePipeline({reflected.program, "fill"});
    FACET_ASSERT_OK(pipeline);
    std::unique_ptr<CommandEncoder> encoder = device().createCommandEncoder();
    encoder->setPipeline(pipeline.value());
    encoder->setBlock(0, block.value());
    encoder->dispatch(1);
    auto list = encoder->finish();
    FACET_ASSERT_OK(list);
    FACET_ASSERT_OK(device().submit(list.value()));
    FACET_ASSERT_OK(device().waitIdle());
    auto bytes = device().readBuffer(out.value(), 0, count * 4);
    FACET_ASSERT_OK(bytes);
    std::vector<uint32_t> words(count);
    std::memcpy(words.data(), bytes.value().data(), count * 4);
    for (uint32_t y = 0; y < 2; ++y)
        for (uint32_t x = 0; x < 4; ++x) EXPECT_EQ(words[y * 4 + x], x * 10 + y) << x << "," << y;

    auto attributes = reflect::vertexAttributes(reflected, kHostAttributes);
    ASSERT_FALSE(attributes.ok());
    EXPECT_NE(attributes.message().find("a compute program has no vertex inputs"), std::string::npos);
}

TEST_P(CreateProgramGpuTest, EmptyProgramIsAnError) {
    fc::CompiledProgram empty;
    empty.target = targetOf(GetParam());
    EXPECT_EQ(errorOf(empty), "createProgram 'bad': the compiled program has no kernel");
}

TEST_P(CreateProgramGpuTest, ProgramForAnotherApiIsAnError) {
    const bool vulkan = GetParam() == Backend::Vulkan;
    // SPIR-V on a GL device, GL's GLSL on Vulkan, and Vulkan GLSL (which no device runs) on either.
    for (fc::Target target : {vulkan ? fc::Target::GlslOpenGL : fc::Target::Spirv, fc::Target::GlslVulkan}) {
        SCOPED_TRACE(fc::targetName(target));
        const fc::CompiledProgram* compiled = compile(kCompute, {"fill"}, target);
        ASSERT_NE(compiled, nullptr);
        const std::string message = errorOf(*compiled);
        EXPECT_NE(message.find(std::string("compiled for target ") + fc::targetName(target)), std::string::npos)
            << message;
        EXPECT_NE(message.find(vulkan ? "runs spirv" : "runs glsl-gl"), std::string::npos) << message;
    }
}

TEST_P(CreateProgramGpuTest, KernelWithoutCodeIsAnError) {
    const fc::CompiledProgram* compiled = compile(kGraphics, {"tintVertex", "tintFragment"});
    ASSERT_NE(compiled, nullptr);
    fc::CompiledProgram stripped = *compiled;
    stripped.kernels[1].spirv.clear();
    stripped.kernels[1].code.clear();
    EXPECT_EQ(errorOf(stripped), std::string("createProgram 'bad': fragment kernel 'tintFragment' has no ") +
                                     (GetParam() == Backend::Vulkan ? "SPIR-V" : "GLSL") + " code");
}

TEST_P(CreateProgramGpuTest, StagesComeFromTheKernels) {
    // A fragment kernel alone stays a fragment stage (it is not made a vertex stage to please the device), so
    // the device says what is missing; a compute kernel beside a graphics one is refused the same way.
    const fc::CompiledProgram* graphics = compile(kGraphics, {"tintVertex", "tintFragment"});
    const fc::CompiledProgram* compute = compile(kCompute, {"fill"});
    ASSERT_NE(graphics, nullptr);
    ASSERT_NE(compute, nullptr);
    fc::CompiledProgram fragmentOnly = *graphics;
    fragmentOnly.kernels.erase(fragmentOnly.kernels.begin());
    EXPECT_NE(errorOf(fragmentOnly).find("a graphics program needs a vertex stage"), std::string::npos);
    fc::CompiledProgram mixed = *graphics;
    mixed.kernels.push_back(compute->kernels[0]);
    EXPECT_NE(errorOf(mixed).find("a compute stage must be alone"), std::string::npos);
}

TEST_P(CreateProgramGpuTest, BlockTheRhiCannotExpressIsAnError) {
    const fc::CompiledProgram* compiled = compile(kCompute, {"fill"});
    ASSERT_NE(compiled, nullptr);
    fc::CompiledProgram volume = *compiled;
    fc::layout::SlotLayout& slot = volume.bindings.blocks[0].layout.slots[0];
    slot.kind = fc::layout::SlotKind::SampledTexture;
    slot.textureShape = fc::layout::TextureShape::Texture3D;
    const std::string message = errorOf(volume);
    EXPECT_NE(message.find("block '" + volume.bindings.blocks[0].parameterName + "'"), std::string::npos) << message;
    EXPECT_NE(message.find("has no RHI texture type yet"), std::string::npos) << message;
}

TEST_P(CreateProgramGpuTest, VertexAttributesThatDoNotFitAreErrors) {
    const fc::CompiledProgram* compiled = compile(kGraphics, {"tintVertex", "tintFragment"});
    ASSERT_NE(compiled, nullptr);
    auto program = reflect::createProgram(device(), *compiled, "tint");
    FACET_ASSERT_OK(program);

    std::vector<reflect::HostVertexAttribute> missing(kHostAttributes.begin(), kHostAttributes.end() - 1);
    auto noUv = reflect::vertexAttributes(program.value(), missing);
    ASSERT_FALSE(noUv.ok());
    EXPECT_EQ(noUv.message(),
              "vertex input 'uv' : TEXCOORD0 (location 0): the host provides no vertex attribute named 'TEXCOORD0'");

    std::vector<reflect::HostVertexAttribute> wrongFormat = kHostAttributes;
    wrongFormat[0].format = VertexFormat::Float4;  // POSITION is a float3
    auto wide = reflect::vertexAttributes(program.value(), wrongFormat);
    ASSERT_FALSE(wide.ok());
    EXPECT_EQ(wide.message(),
              "vertex input 'position' : POSITION (location 2) is a float3, which the host's Float4 attribute "
              "does not hold");

    // Semantics compare ignoring case, as in HLSL and Slang.
    std::vector<reflect::HostVertexAttribute> lower = kHostAttributes;
    for (reflect::HostVertexAttribute& a : lower)
        for (char& c : a.semantic) c = char(std::tolower(static_cast<unsigned char>(c)));
    FACET_ASSERT_OK(reflect::vertexAttributes(program.value(), lower));
}

FACET_GPU_TEST_SUITE(CreateProgramGpuTest);

}  // namespace
}  // namespace facet::test
