#pragma once
// The CPU-side fixture of the block cursor tests: one inline module with every kind of field a cursor writes
// (matrices in both layouts, arrays of scalars and of structs holding textures, generic light composites), its
// blocks laid out through the Session and created on the null device (tests/unit/NullDevice.h), so the tests
// read back exactly the bytes and bindings the cursor wrote.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <string>

#include "../unit/NullDevice.h"
#include "facet/compiler/Session.h"
#include "facet/rhi/reflect/BlockCursor.h"
#include "facet/rhi/reflect/ReflectedLayout.h"

namespace facet::test {

inline constexpr const char* kCursorModule = R"(
interface IEnv { float energy(); };
struct PointLight : IEnv {
    float3 position; float range; float3 color; float intensity;
    float energy() { return intensity; }
};
struct DirectionalLight : IEnv {
    float3 direction; float intensity; float3 color;
    float energy() { return intensity; }
};
struct LightArray<L : IEnv, let N : int> : IEnv {
    int count; L lights[N];
    float energy() { return float(count); }
};
struct LightPair<H : IEnv, T : IEnv> : IEnv {
    H head; T tail;
    float energy() { return head.energy() + tail.energy(); }
};
struct Item { float4 color; Texture2D tex; int tag; };
struct Everything {
    float4x4 m4;
    float3x3 m3;
    column_major float4x4 c4;
    column_major float3x3 c3;
    float2x3 m23;
    float weights[3];
    int4 ivec;
    uint u;
    bool flag;
    float3 v3;
    float f;
    Item items[2];
    SamplerState samp;
    StructuredBuffer<float> data;
    LightPair<LightArray<PointLight, 2>, DirectionalLight> lights;
};
enum Mode { Off, On, Blink };
struct Cell { float4 tint; Texture2D layers[2]; };
struct Holder {
    Mode mode;
    Cell cells[3];
    ConstantBuffer<DirectionalLight> sun;
    ParameterBlock<DirectionalLight> child;
};
)";

/// A laid-out block type and a null-device ParameterBlock made from it.
class CursorFixture : public ::testing::Test {
protected:
    void SetUp() override {
        auto module = m_session.loadModuleFromSource("cursor_test.slang", kCursorModule);
        ASSERT_TRUE(module.ok()) << module.message();
        m_module = module.value();
    }

    /// Lays out `type` and creates a fresh block of it; fails the test on any error.
    void makeBlock(const std::string& type) {
        auto t = m_session.findType(*m_module, type);
        ASSERT_TRUE(t.ok()) << t.message();
        auto layout = m_session.parameterBlockLayout(t.value());
        ASSERT_TRUE(layout.ok()) << layout.message();
        m_layout = layout.value();
        auto desc = rhi::reflect::toBlockLayoutDesc(*m_layout);
        ASSERT_TRUE(desc.ok()) << desc.message();
        auto blockLayout = m_device.createBlockLayout(desc.value());
        ASSERT_TRUE(blockLayout.ok()) << blockLayout.message();
        auto block = m_device.createParameterBlock(blockLayout.value());
        ASSERT_TRUE(block.ok()) << block.message();
        m_block = block.value();
    }

    rhi::reflect::BlockCursor cursor() { return rhi::reflect::BlockCursor(*m_block, *m_layout); }

    /// The reflected offset of a path (fails the test when reflection has no such field).
    uint32_t offsetOf(const std::string& path) {
        const compiler::layout::UniformField* f = m_layout->findField(path);
        EXPECT_NE(f, nullptr) << "reflection has no field " << path;
        return f ? f->offset : 0;
    }

    /// The 32-bit word at a byte offset of the block's uniform data.
    template <class T = float>
    T word(uint32_t offset) const {
        T v{};
        const auto& bytes = m_block->uniformBytes();
        if (offset + sizeof(T) <= bytes.size()) std::memcpy(&v, bytes.data() + offset, sizeof(T));
        return v;
    }

    /// The slot index of a slot name.
    uint32_t slotOf(const std::string& name) {
        uint32_t index = ~0u;
        EXPECT_NE(m_layout->findSlot(name, &index), nullptr) << "no slot " << name;
        return index;
    }

    rhi::Ref<rhi::Texture> texture(const std::string& label) {
        rhi::TextureDesc desc;
        desc.label = label;
        auto t = m_device.createTexture(desc);
        EXPECT_TRUE(t.ok()) << t.message();
        return t.ok() ? t.value() : nullptr;
    }

    compiler::Session m_session;
    compiler::Module* m_module = nullptr;
    NullDevice m_device;
    const compiler::layout::BlockBindingLayout* m_layout = nullptr;
    rhi::Ref<rhi::ParameterBlock> m_block;
};

}  // namespace facet::test
