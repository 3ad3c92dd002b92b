#include "facet/render/Renderer.h"

#include <chrono>

#include "DesignSupport.h"
#include "facet/render/GltfLoader.h"

namespace facet::render {

using namespace rhi;
using Clock = std::chrono::steady_clock;

namespace {

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

Result<Camera> chooseCamera(const Scene& scene, int32_t index) {
    if (index >= 0) {
        if (size_t(index) >= scene.cameras.size())
            return makeError("--camera " + std::to_string(index) + ": the scene has " +
                             std::to_string(scene.cameras.size()) + " camera(s)");
        return scene.cameras[size_t(index)];
    }
    if (!scene.cameras.empty()) return scene.cameras.front();
    return defaultCamera(scene);
}

FrameView frameViewOf(const Camera& camera, uint32_t width, uint32_t height) {
    glm::mat4 projection = camera.projection(float(width) / float(height));
    projection[1][1] = -projection[1][1];  // row 0 of the image is the top (docs/rhi.md)
    FrameView view;
    view.viewProj = projection * camera.view;
    view.cameraPosition = camera.position;
    view.exposure = 1.0f;
    return view;
}

Renderer::~Renderer() {
    if (m_design) (void)m_device.waitIdle();
}

Result<std::unique_ptr<Renderer>> Renderer::create(Device& device, const Scene& scene, const RenderOptions& options) {
    std::unique_ptr<Renderer> renderer(new Renderer(device, scene));
    Status status = renderer->initialize(options);
    if (!status.ok()) return status.error();
    return renderer;
}

Status Renderer::initialize(const RenderOptions& options) {
    auto start = Clock::now();
    m_width = options.width;
    m_height = options.height;
    auto camera = chooseCamera(m_scene, options.camera);
    if (!camera.ok()) return camera.error();
    m_view = frameViewOf(camera.value(), m_width, m_height);
    std::vector<FrameView> cameraViews;  // every camera of the scene, for designs that keep one block per camera
    for (const Camera& c : m_scene.cameras) cameraViews.push_back(frameViewOf(c, m_width, m_height));
    if (cameraViews.empty()) cameraViews.push_back(m_view);
    const uint32_t activeCamera = options.camera >= 0 ? uint32_t(options.camera) : 0;

    auto gpu = GpuScene::upload(m_device, m_scene);
    if (!gpu.ok()) return gpu.error();
    m_gpu = std::make_unique<GpuScene>(std::move(gpu.value()));
    m_uploadSeconds = secondsSince(start);

    TextureDesc color;
    color.width = m_width;
    color.height = m_height;
    color.format = kColorFormat;
    color.usage = TextureUsage::RenderTarget | TextureUsage::CopySource;
    color.label = "facet-render color";
    auto colorTexture = m_device.createTexture(color);
    if (!colorTexture.ok()) return colorTexture.error();
    m_color = colorTexture.value();
    TextureDesc depth = color;
    depth.format = kDepthFormat;
    depth.usage = TextureUsage::RenderTarget;
    depth.label = "facet-render depth";
    auto depthTexture = m_device.createTexture(depth);
    if (!depthTexture.ok()) return depthTexture.error();
    m_depth = depthTexture.value();
    if (m_device.info().limits.timestamps) {
        auto pool = m_device.createQueryPool(2);
        if (!pool.ok()) return pool.error();
        m_timestamps = pool.value();
    }

    m_shaders = std::make_unique<ShaderSystem>(m_device);
    std::vector<DrawState> drawStates = drawStatesOfDraws(m_scene, options.cullFaces);
    const glm::vec3 viewer = cameraViews[std::min<size_t>(activeCamera, cameraViews.size() - 1)].cameraPosition;
    std::vector<uint32_t> drawOrder = sortedDrawOrder(m_scene, drawStates, viewer);
    m_context = std::unique_ptr<DesignContext>(new DesignContext{m_device, m_scene, *m_gpu, *m_shaders, std::move(drawOrder),
                                                                 std::move(drawStates), std::move(cameraViews), activeCamera});
    switch (options.design) {
        case DesignKind::Uber: m_design = createUberDesign(*m_context); break;
        case DesignKind::Preprocessor: m_design = createPreprocessorDesign(*m_context); break;
        case DesignKind::Blocks: m_design = createBlocksDesign(*m_context); break;
        case DesignKind::Interfaces: m_design = createInterfacesDesign(*m_context); break;
    }
    Status loaded = m_design->load();
    if (!loaded.ok()) return makeError(std::string(designName(options.design)) + " design: " + loaded.message());
    m_loadSeconds = secondsSince(start);
    return {};
}

Result<FrameTiming> Renderer::renderFrame() {
    FrameTiming timing;
    auto start = Clock::now();
    std::unique_ptr<CommandEncoder> encoder = m_device.createCommandEncoder();
    if (m_timestamps) encoder->writeTimestamp(m_timestamps, 0);
    RenderPassDesc pass;
    ColorAttachment color;
    color.texture = m_color;
    color.clearColor[0] = 0.02f;
    color.clearColor[1] = 0.02f;
    color.clearColor[2] = 0.03f;
    color.clearColor[3] = 1.0f;
    pass.colors.push_back(color);
    DepthAttachment depth;
    depth.texture = m_depth;
    depth.store = StoreOp::DontCare;
    pass.depth = depth;
    encoder->beginRenderPass(pass);
    encoder->setViewport(Viewport{0, 0, float(m_width), float(m_height), 0, 1});
    encoder->setScissor(0, 0, m_width, m_height);
    Status encoded = m_design->encodeFrame(*encoder, m_view);
    encoder->endRenderPass();
    if (m_timestamps) encoder->writeTimestamp(m_timestamps, 1);
    auto list = encoder->finish();
    if (!encoded.ok()) return encoded.error();
    if (!list.ok()) return list.error();
    timing.encodeSeconds = secondsSince(start);

    auto submitStart = Clock::now();
    auto serial = m_device.submit(list.value());
    if (!serial.ok()) return serial.error();
    FACET_TRY(m_device.waitIdle());
    timing.submitToIdleSeconds = secondsSince(submitStart);
    if (m_timestamps) {
        auto times = m_device.readTimestamps(m_timestamps, 0, 2);
        if (!times.ok()) return times.error();
        timing.gpuSeconds = double(times.value()[1] - times.value()[0]) * 1e-9;
    }
    return timing;
}

Result<Image> Renderer::readColor() {
    auto bytes = m_device.readTexture(m_color, 0, 0);
    if (!bytes.ok()) return bytes.error();
    return Image{m_width, m_height, std::move(bytes.value())};
}

}  // namespace facet::render
