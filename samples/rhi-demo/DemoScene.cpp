#include "DemoScene.h"

#define GLM_FORCE_DEPTH_ZERO_TO_ONE  // Vulkan's clip depth; the GL backend selects the same with glClipControl
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "facet/backends/GlslProgram.h"

namespace facet::demo {

using namespace rhi;

namespace {

const char* kVertex = R"(#version 450
layout(std140, BIND(0, 0, 0)) uniform Camera { mat4 viewProjection; vec4 lightDirection; } camera;
layout(std140, BIND(2, 0, 1)) uniform Object { mat4 model; vec4 tint; } object;
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 0) out vec3 vNormal;
layout(location = 1) out vec2 vUv;
void main() {
    vNormal = mat3(object.model) * normal;
    vUv = uv;
    gl_Position = camera.viewProjection * object.model * vec4(position, 1.0);
}
)";

const char* kFragment = R"(#version 450
layout(std140, BIND(0, 0, 0)) uniform Camera { mat4 viewProjection; vec4 lightDirection; } camera;
layout(std140, BIND(2, 0, 1)) uniform Object { mat4 model; vec4 tint; } object;
#ifdef FACET_VK
layout(set = 1, binding = 1) uniform texture2D albedo;
layout(set = 1, binding = 2) uniform sampler albedoSampler;
#else
layout(binding = 0) uniform sampler2D albedo_albedoSampler;
#endif
layout(location = 0) in vec3 vNormal;
layout(location = 1) in vec2 vUv;
layout(location = 0) out vec4 outColor;
void main() {
    float diffuse = max(dot(normalize(vNormal), -camera.lightDirection.xyz), 0.0);
    vec3 base = texture(TEX2D(albedo, albedoSampler), vUv).rgb * object.tint.rgb;
    outColor = vec4(base * (0.15 + 0.85 * diffuse), 1.0);
}
)";

struct Vertex {
    float position[3];
    float normal[3];
    float uv[2];
};

/// A unit cube with outward faces wound counter-clockwise as seen from outside.
void cubeMesh(std::vector<Vertex>& vertices, std::vector<uint16_t>& indices) {
    const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const glm::vec3& n : normals) {
        glm::vec3 u = glm::abs(n.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        glm::vec3 v = glm::cross(n, u);
        uint16_t base = uint16_t(vertices.size());
        const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (const auto& c : corners) {
            glm::vec3 p = 0.5f * (n + c[0] * u + c[1] * v);
            vertices.push_back({{p.x, p.y, p.z}, {n.x, n.y, n.z}, {(c[0] + 1) * 0.5f, (c[1] + 1) * 0.5f}});
        }
        // u x v = n, so (0, 1, 2) turns counter-clockwise around n.
        for (uint16_t i : {0, 1, 2, 0, 2, 3}) indices.push_back(uint16_t(base + i));
    }
}

std::vector<uint32_t> pattern(uint32_t size, bool stripes) {
    std::vector<uint32_t> texels(size * size);
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            bool on = stripes ? ((x / 4) % 2 == 0) : (((x / 8) + (y / 8)) % 2 == 0);
            texels[y * size + x] = on ? 0xFFF0F0F0u : 0xFF404040u;
        }
    return texels;
}

}  // namespace

Result<std::unique_ptr<DemoScene>> DemoScene::create(Device& device, uint32_t width, uint32_t height) {
    std::unique_ptr<DemoScene> scene(new DemoScene(device));
    FACET_TRY(scene->build(width, height));
    return scene;
}

uint32_t DemoScene::drawCount() const { return uint32_t(m_objects.size()); }

Status DemoScene::build(uint32_t width, uint32_t height) {
    Device& d = m_device;
    TextureDesc color;
    color.width = width;
    color.height = height;
    color.usage = TextureUsage::RenderTarget | TextureUsage::CopySource;
    color.label = "demo color";
    auto colorTex = d.createTexture(color);
    if (!colorTex.ok()) return colorTex.error();
    m_color = colorTex.value();
    TextureDesc depth = color;
    depth.format = Format::Depth32Float;
    depth.usage = TextureUsage::RenderTarget;
    depth.label = "demo depth";
    auto depthTex = d.createTexture(depth);
    if (!depthTex.ok()) return depthTex.error();
    m_depth = depthTex.value();

    auto cameraLayout = d.createBlockLayout(BlockLayoutBuilder("Camera", 80).build());
    auto materialLayout = d.createBlockLayout(
        BlockLayoutBuilder("Material").texture("albedo").sampler("albedoSampler").pair("albedo", "albedoSampler").build());
    auto objectLayout = d.createBlockLayout(BlockLayoutBuilder("Object", 80).build());
    if (!cameraLayout.ok()) return cameraLayout.error();
    if (!materialLayout.ok()) return materialLayout.error();
    if (!objectLayout.ok()) return objectLayout.error();

    auto program = createGlslProgram(d, {{ShaderStage::Vertex, kVertex}, {ShaderStage::Fragment, kFragment}},
                                     {cameraLayout.value(), materialLayout.value(), objectLayout.value()}, "demo");
    if (!program.ok()) return program.error();
    GraphicsPipelineDesc pipeline;
    pipeline.label = "demo";
    pipeline.program = program.value();
    pipeline.vertexBuffers = {{sizeof(Vertex), false}};
    pipeline.attributes = {{0, 0, VertexFormat::Float3, 0}, {1, 0, VertexFormat::Float3, 12},
                           {2, 0, VertexFormat::Float2, 24}};
    pipeline.raster = {CullMode::Back, FrontFace::CounterClockwise};
    pipeline.depth = {true, true, CompareOp::Less};
    pipeline.depthFormat = Format::Depth32Float;
    auto created = d.createGraphicsPipeline(pipeline);
    if (!created.ok()) return created.error();
    m_pipeline = created.value();

    std::vector<Vertex> vertices;
    std::vector<uint16_t> indices;
    cubeMesh(vertices, indices);
    m_indexCount = uint32_t(indices.size());
    auto vb = d.createBuffer({vertices.size() * sizeof(Vertex), BufferUsage::Vertex, MemoryLocation::DeviceLocal, "cube"},
                             vertices.data());
    auto ib = d.createBuffer({indices.size() * 2, BufferUsage::Index, MemoryLocation::DeviceLocal, "cube indices"},
                             indices.data());
    if (!vb.ok()) return vb.error();
    if (!ib.ok()) return ib.error();
    m_vertices = vb.value();
    m_indices = ib.value();

    SamplerDesc samplerDesc;
    samplerDesc.maxAnisotropy = 4.0f;
    auto sampler = d.createSampler(samplerDesc);
    if (!sampler.ok()) return sampler.error();
    for (bool stripes : {false, true}) {
        TextureDesc t;
        t.width = t.height = 64;
        t.usage = TextureUsage::Sampled | TextureUsage::CopyDestination;
        t.label = stripes ? "stripes" : "checker";
        auto texture = d.createTexture(t);
        if (!texture.ok()) return texture.error();
        std::vector<uint32_t> texels = pattern(64, stripes);
        FACET_TRY(d.writeTexture(texture.value(), 0, 0, texels.data(), texels.size() * 4));
        auto block = d.createParameterBlock(materialLayout.value());
        if (!block.ok()) return block.error();
        FACET_TRY(block.value()->setTexture("albedo", texture.value()));
        FACET_TRY(block.value()->setSampler("albedoSampler", sampler.value()));
        FACET_TRY(block.value()->commit());
        m_materials.push_back(block.value());
    }

    auto camera = d.createParameterBlock(cameraLayout.value());
    if (!camera.ok()) return camera.error();
    m_camera = camera.value();
    glm::mat4 projection = glm::perspective(glm::radians(45.0f), float(width) / float(height), 0.1f, 50.0f);
    projection[1][1] *= -1.0f;  // row 0 of every backend's image is NDC y = -1: flip so the PNG is upright
    glm::mat4 view = glm::lookAt(glm::vec3(0, 4.5f, 7.5f), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
    glm::mat4 viewProjection = projection * view;
    glm::vec4 light = glm::vec4(glm::normalize(glm::vec3(-0.4f, -1.0f, -0.6f)), 0.0f);
    FACET_TRY(m_camera->setUniformBytes(0, glm::value_ptr(viewProjection), 64));
    FACET_TRY(m_camera->setUniformBytes(64, glm::value_ptr(light), 16));
    FACET_TRY(m_camera->commit());

    for (int z = -1; z <= 1; ++z)
        for (int x = -1; x <= 1; ++x) {
            auto block = d.createParameterBlock(objectLayout.value());
            if (!block.ok()) return block.error();
            m_objects.push_back(block.value());
        }
    return {};
}

Status DemoScene::renderFrame(float seconds) {
    // Object transforms change per frame: re-commit the object blocks (after the last frame finished).
    FACET_TRY(m_device.waitIdle());
    int i = 0;
    for (int z = -1; z <= 1; ++z)
        for (int x = -1; x <= 1; ++x, ++i) {
            glm::mat4 model = glm::translate(glm::mat4(1.0f), glm::vec3(x * 1.8f, 0, z * 1.8f));
            model = glm::rotate(model, seconds + 0.4f * float(i), glm::vec3(0.3f, 1.0f, 0.2f));
            glm::vec4 tint(0.45f + 0.5f * float((i * 37) % 5) / 4.0f, 0.5f + 0.4f * float((i * 11) % 3) / 2.0f,
                           0.55f + 0.4f * float((i * 23) % 4) / 3.0f, 1.0f);
            FACET_TRY(m_objects[i]->setUniformBytes(0, glm::value_ptr(model), 64));
            FACET_TRY(m_objects[i]->setUniformBytes(64, glm::value_ptr(tint), 16));
            FACET_TRY(m_objects[i]->commit());
        }
    std::unique_ptr<CommandEncoder> encoder = m_device.createCommandEncoder();
    RenderPassDesc pass;
    ColorAttachment colorAttachment;
    colorAttachment.texture = m_color;
    const float clear[4] = {0.08f, 0.09f, 0.12f, 1.0f};
    std::copy(clear, clear + 4, colorAttachment.clearColor);
    pass.colors.push_back(colorAttachment);
    pass.depth = DepthAttachment{m_depth, LoadOp::Clear, StoreOp::DontCare, 1.0f};
    encoder->beginRenderPass(pass);
    encoder->setPipeline(m_pipeline);
    encoder->setBlock(0, m_camera);
    encoder->setVertexBuffer(0, m_vertices);
    encoder->setIndexBuffer(m_indices, IndexFormat::Uint16);
    for (size_t o = 0; o < m_objects.size(); ++o) {
        encoder->setBlock(1, m_materials[o % 2]);
        encoder->setBlock(2, m_objects[o]);
        encoder->drawIndexed(m_indexCount);
    }
    encoder->endRenderPass();
    auto list = encoder->finish();
    if (!list.ok()) return list.error();
    auto serial = m_device.submit(list.value());
    if (!serial.ok()) return serial.error();
    return {};
}

Result<Image> DemoScene::readColor() {
    auto bytes = m_device.readTexture(m_color);
    if (!bytes.ok()) return bytes.error();
    return Image{m_color->desc().width, m_color->desc().height, std::move(bytes.value())};
}

}  // namespace facet::demo
