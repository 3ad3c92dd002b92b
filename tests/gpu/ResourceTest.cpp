// Buffers and textures on every backend: creation with data, mapping, readback, every texture format, mips and
// cube faces round-tripped through writeTexture/readTexture, float render targets, and the device's report.
#include <cstring>

#include "GpuTest.h"

namespace facet::test {
namespace {

using namespace rhi;

class Resources : public GpuTest {};

TEST_P(Resources, DeviceReportsNameVersionAndLimits) {
    const DeviceInfo& info = device().info();
    EXPECT_EQ(info.backend, GetParam());
    EXPECT_FALSE(info.deviceName.empty());
    if (GetParam() == Backend::Vulkan) EXPECT_EQ(info.apiVersion.rfind("Vulkan 1.3", 0), 0u) << info.apiVersion;
    else EXPECT_EQ(info.apiVersion.rfind("OpenGL 4.5", 0), 0u) << info.apiVersion;
    EXPECT_GE(info.limits.maxTextureSize2D, 4096u);
    EXPECT_GE(info.limits.maxUniformBufferRange, 16384u);
    EXPECT_GE(info.limits.maxBoundBlocks, 4u);
    EXPECT_GT(info.limits.uniformBufferOffsetAlignment, 0u);
    EXPECT_GE(info.limits.maxComputeWorkGroupInvocations, 128u);
}

TEST_P(Resources, BufferUploadMapAndReadback) {
    std::vector<uint32_t> data(1024);
    for (uint32_t i = 0; i < data.size(); ++i) data[i] = i * 2654435761u;
    auto deviceLocal = device().createBuffer(
        {4096, BufferUsage::Storage | BufferUsage::CopySource | BufferUsage::CopyDestination,
         MemoryLocation::DeviceLocal, "device local"},
        data.data());
    FACET_ASSERT_OK(deviceLocal);
    EXPECT_EQ(deviceLocal.value()->mappedData(), nullptr);
    auto read = device().readBuffer(deviceLocal.value(), 0, 4096);
    FACET_ASSERT_OK(read);
    EXPECT_EQ(std::memcmp(read.value().data(), data.data(), 4096), 0);

    // Partial write then partial read.
    const uint32_t patch[2] = {0xDEADBEEF, 0xCAFEF00D};
    FACET_ASSERT_OK(device().writeBuffer(deviceLocal.value(), 16, patch, 8));
    auto part = device().readBuffer(deviceLocal.value(), 12, 16);
    FACET_ASSERT_OK(part);
    uint32_t words[4];
    std::memcpy(words, part.value().data(), 16);
    EXPECT_EQ(words[0], data[3]);
    EXPECT_EQ(words[1], 0xDEADBEEF);
    EXPECT_EQ(words[2], 0xCAFEF00D);
    EXPECT_EQ(words[3], data[6]);

    // Upload through a mapped buffer, copy on the GPU, read through a mapped readback buffer.
    auto upload = device().createBuffer({4096, BufferUsage::CopySource, MemoryLocation::HostUpload, "upload"});
    auto readback = device().createBuffer({4096, BufferUsage::CopyDestination, MemoryLocation::HostReadback, "rb"});
    FACET_ASSERT_OK(upload);
    FACET_ASSERT_OK(readback);
    ASSERT_NE(upload.value()->mappedData(), nullptr);
    for (uint32_t i = 0; i < 1024; ++i) static_cast<uint32_t*>(upload.value()->mappedData())[i] = ~data[i];
    auto encoder = device().createCommandEncoder();
    encoder->copyBuffer(upload.value(), 0, deviceLocal.value(), 0, 4096);
    encoder->copyBuffer(deviceLocal.value(), 1024, readback.value(), 0, 3072);
    auto list = encoder->finish();
    FACET_ASSERT_OK(list);
    FACET_ASSERT_OK(device().submit(list.value()));
    FACET_ASSERT_OK(device().waitIdle());
    const uint32_t* result = static_cast<const uint32_t*>(readback.value()->mappedData());
    for (uint32_t i = 0; i < 768; ++i) ASSERT_EQ(result[i], ~data[256 + i]) << i;
}

struct FormatCase {
    Format format;
    uint32_t texelSize;
};

TEST_P(Resources, EveryFormatRoundTripsWithMipsAndCubeFaces) {
    for (FormatCase f : {FormatCase{Format::RGBA8Unorm, 4}, FormatCase{Format::RGBA8Srgb, 4},
                         FormatCase{Format::RGBA16Float, 8}, FormatCase{Format::RGBA32Float, 16},
                         FormatCase{Format::R32Float, 4}, FormatCase{Format::R32Uint, 4}}) {
        SCOPED_TRACE(std::string(formatName(f.format)));
        for (TextureType type : {TextureType::Texture2D, TextureType::TextureCube}) {
            TextureDesc desc;
            desc.type = type;
            desc.format = f.format;
            desc.width = desc.height = 16;
            desc.mipLevels = 3;
            desc.usage = TextureUsage::Sampled | TextureUsage::CopyDestination | TextureUsage::CopySource;
            desc.label = "round trip";
            auto texture = device().createTexture(desc);
            FACET_ASSERT_OK(texture);
            for (uint32_t layer = 0; layer < texture.value()->layerCount(); ++layer) {
                for (uint32_t mip = 0; mip < 3; ++mip) {
                    uint32_t side = 16 >> mip;
                    std::vector<uint8_t> bytes(side * side * f.texelSize);
                    for (size_t i = 0; i < bytes.size(); ++i)
                        // Keep half and float bit patterns finite: the top byte of each 16-bit half stays small.
                        bytes[i] = uint8_t((i * 7 + mip * 31 + layer * 5) & (i % 2 ? 0x3F : 0xFF));
                    FACET_ASSERT_OK(device().writeTexture(texture.value(), mip, layer, bytes.data(), bytes.size()));
                    auto back = device().readTexture(texture.value(), mip, layer);
                    FACET_ASSERT_OK(back);
                    ASSERT_EQ(back.value(), bytes) << "mip " << mip << " layer " << layer;
                }
            }
        }
    }
}

TEST_P(Resources, DepthTargetClearsAndReadsBack) {
    TextureDesc desc;
    desc.format = Format::Depth32Float;
    desc.width = desc.height = 8;
    desc.usage = TextureUsage::RenderTarget | TextureUsage::CopySource;
    desc.label = "depth";
    auto depth = device().createTexture(desc);
    FACET_ASSERT_OK(depth);
    auto encoder = device().createCommandEncoder();
    RenderPassDesc pass;
    pass.depth = DepthAttachment{depth.value(), LoadOp::Clear, StoreOp::Store, 0.375f};
    encoder->beginRenderPass(pass);
    encoder->endRenderPass();
    auto list = encoder->finish();
    FACET_ASSERT_OK(list);
    FACET_ASSERT_OK(device().submit(list.value()));
    auto texels = device().readTexture(depth.value());
    FACET_ASSERT_OK(texels);
    float value;
    std::memcpy(&value, texels.value().data(), 4);
    EXPECT_EQ(value, 0.375f);
}

TEST_P(Resources, FloatRenderTargetsKeepFullPrecision) {
    for (Format format : {Format::RGBA16Float, Format::RGBA32Float}) {
        SCOPED_TRACE(std::string(formatName(format)));
        TextureDesc desc;
        desc.format = format;
        desc.width = desc.height = 4;
        desc.usage = TextureUsage::RenderTarget | TextureUsage::CopySource;
        desc.label = "float target";
        auto target = device().createTexture(desc);
        FACET_ASSERT_OK(target);
        auto encoder = device().createCommandEncoder();
        RenderPassDesc pass;
        ColorAttachment color;
        color.texture = target.value();
        const float clear[4] = {1.5f, -2.0f, 0.25f, 1000.0f};  // outside [0, 1]: float targets do not clamp
        std::memcpy(color.clearColor, clear, sizeof(clear));
        pass.colors.push_back(color);
        encoder->beginRenderPass(pass);
        encoder->endRenderPass();
        auto list = encoder->finish();
        FACET_ASSERT_OK(list);
        FACET_ASSERT_OK(device().submit(list.value()));
        auto texels = device().readTexture(target.value());
        FACET_ASSERT_OK(texels);
        if (format == Format::RGBA32Float) {
            float v[4];
            std::memcpy(v, texels.value().data(), 16);
            for (int c = 0; c < 4; ++c) EXPECT_EQ(v[c], clear[c]) << "channel " << c;
        } else {
            uint16_t h[4];
            std::memcpy(h, texels.value().data(), 8);
            const uint16_t expected[4] = {0x3E00, 0xC000, 0x3400, 0x63D0};  // IEEE half of the clear values
            for (int c = 0; c < 4; ++c) EXPECT_EQ(h[c], expected[c]) << "channel " << c;
        }
    }
}

TEST_P(Resources, SamplersWithAnisotropyAndCompare) {
    SamplerDesc aniso;
    aniso.maxAnisotropy = 16.0f;
    aniso.addressU = AddressMode::MirroredRepeat;
    aniso.addressV = AddressMode::ClampToBorder;
    FACET_ASSERT_OK(device().createSampler(aniso));
    SamplerDesc compare;
    compare.compareEnable = true;
    compare.compareOp = CompareOp::Greater;
    FACET_ASSERT_OK(device().createSampler(compare));
    SamplerDesc bad;
    bad.maxAnisotropy = 0.5f;
    auto refused = device().createSampler(bad);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.message().find("maxAnisotropy"), std::string::npos) << refused.message();
}

FACET_GPU_TEST_SUITE(Resources);

}  // namespace
}  // namespace facet::test
