// Block cursor writes on the CPU: every reflected field path, walked with the cursor, reaches the reflected
// offset; values land there with the right bytes; matrices are stored vector by vector at the matrix stride in
// the declared layout; whole structs and arrays go in by setBytes; resources reach the slot element the
// reflection names.
#include <cctype>

#include "CursorFixture.h"

namespace facet::test {
namespace {

using rhi::reflect::BlockCursor;
using namespace compiler::layout;

/// Walks a reflected path ("lights.head.lights[1].position") with the cursor, step by step.
BlockCursor walk(BlockCursor c, const std::string& path) {
    size_t i = 0;
    while (i < path.size()) {
        if (path[i] == '.') {
            ++i;
        } else if (path[i] == '[') {
            size_t end = path.find(']', i);
            c = c[uint32_t(std::stoul(path.substr(i + 1, end - i - 1)))];
            i = end + 1;
        } else {
            size_t end = path.find_first_of(".[", i);
            if (end == std::string::npos) end = path.size();
            c = c[std::string_view(path).substr(i, end - i)];
            i = end;
        }
    }
    return c;
}

class BlockCursorWrites : public CursorFixture {};

TEST_F(BlockCursorWrites, EveryReflectedPathReachesItsOffset) {
    makeBlock("Everything");
    ASSERT_GT(m_layout->uniformFields.size(), 30u);
    for (const UniformField& f : m_layout->uniformFields) {
        BlockCursor c = walk(cursor(), f.path);
        ASSERT_TRUE(c.valid()) << c.status().message();
        EXPECT_EQ(c.offset(), f.offset) << f.path;
        EXPECT_EQ(c.path(), "Everything." + f.path);
        EXPECT_EQ(c.node()->size, f.size) << f.path;
    }
}

TEST_F(BlockCursorWrites, LeavesOfEveryPathGetDistinctValues) {
    makeBlock("Everything");
    // Each leaf component gets the value 1000 * (field index) + component, as its own scalar kind.
    uint32_t leaves = 0;
    for (size_t i = 0; i < m_layout->uniformFields.size(); ++i) {
        const UniformField& f = m_layout->uniformFields[i];
        if (f.kind != LayoutKind::Scalar && f.kind != LayoutKind::Vector) continue;
        const uint32_t n = f.kind == LayoutKind::Vector ? f.type->cols : 1;
        BlockCursor c = walk(cursor(), f.path);
        Status s;
        if (compiler::ast::isFloatScalar(f.type->scalar)) {
            float v[4];
            for (uint32_t k = 0; k < n; ++k) v[k] = float(1000 * i + k);
            s = c.setFloats(v, n);
        } else if (f.type->scalar == compiler::ast::ScalarKind::Int) {
            int32_t v[4];
            for (uint32_t k = 0; k < n; ++k) v[k] = int32_t(1000 * i + k);
            s = c.setInts(v, n);
        } else if (f.type->scalar == compiler::ast::ScalarKind::UInt) {
            uint32_t v[4];
            for (uint32_t k = 0; k < n; ++k) v[k] = uint32_t(1000 * i + k);
            s = c.setUInts(v, n);
        } else {
            s = c.set(true);
        }
        ASSERT_TRUE(s.ok()) << f.path << ": " << s.message();
        ++leaves;
    }
    EXPECT_GT(leaves, 20u);
    for (size_t i = 0; i < m_layout->uniformFields.size(); ++i) {
        const UniformField& f = m_layout->uniformFields[i];
        if (f.kind != LayoutKind::Scalar && f.kind != LayoutKind::Vector) continue;
        const uint32_t n = f.kind == LayoutKind::Vector ? f.type->cols : 1;
        for (uint32_t k = 0; k < n; ++k) {
            const uint32_t at = f.offset + 4 * k;
            if (compiler::ast::isFloatScalar(f.type->scalar)) {
                EXPECT_EQ(word<float>(at), float(1000 * i + k)) << f.path << " component " << k;
            } else if (f.type->scalar == compiler::ast::ScalarKind::Bool) {
                EXPECT_EQ(word<uint32_t>(at), 1u) << f.path;
            } else {
                EXPECT_EQ(word<uint32_t>(at), uint32_t(1000 * i + k)) << f.path << " component " << k;
            }
        }
    }
}

TEST_F(BlockCursorWrites, ScalarsOfEachKind) {
    makeBlock("Everything");
    ASSERT_TRUE(cursor()["f"].set(2.5f).ok());
    ASSERT_TRUE(cursor()["u"].set(7u).ok());
    ASSERT_TRUE(cursor()["items"][1]["tag"].set(-3).ok());
    ASSERT_TRUE(cursor()["flag"].set(true).ok());
    EXPECT_EQ(word<float>(offsetOf("f")), 2.5f);
    EXPECT_EQ(word<uint32_t>(offsetOf("u")), 7u);
    EXPECT_EQ(word<int32_t>(offsetOf("items[1].tag")), -3);
    EXPECT_EQ(word<uint32_t>(offsetOf("flag")), 1u);  // a std140 bool is a 32-bit 1
    ASSERT_TRUE(cursor()["flag"].set(false).ok());
    EXPECT_EQ(word<uint32_t>(offsetOf("flag")), 0u);
}

TEST_F(BlockCursorWrites, RowMajorMatricesStoreRowsAtTheStride) {
    makeBlock("Everything");
    float m[16];
    for (int i = 0; i < 16; ++i) m[i] = float(i + 1);  // m[row][col] = 4 * row + col + 1
    ASSERT_TRUE(cursor()["m4"].setFloats(m, 16).ok());
    const UniformField* m4 = m_layout->findField("m4");
    ASSERT_EQ(m4->matrixLayout, MatrixLayout::RowMajor);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_EQ(word(m4->offset + r * m4->matrixStride + 4 * c), m[4 * r + c]);

    float m3[9];
    for (int i = 0; i < 9; ++i) m3[i] = float(10 + i);
    ASSERT_TRUE(cursor()["m3"].setFloats(m3, 9).ok());
    const UniformField* f3 = m_layout->findField("m3");
    EXPECT_EQ(f3->matrixStride, 16u);  // std140: every stored vector takes 16 bytes
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) EXPECT_EQ(word(f3->offset + r * 16 + 4 * c), m3[3 * r + c]);
        EXPECT_EQ(word(f3->offset + r * 16 + 12), 0.0f) << "the padding after row " << r << " is left alone";
    }

    float m23[6] = {1, 2, 3, 4, 5, 6};  // two rows of three
    ASSERT_TRUE(cursor()["m23"].setFloats(m23, 6).ok());
    const UniformField* f23 = m_layout->findField("m23");
    for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(word(f23->offset + r * f23->matrixStride + 4 * c), m23[3 * r + c]);
}

TEST_F(BlockCursorWrites, ColumnMajorMatricesStoreColumns) {
    makeBlock("Everything");
    const UniformField* c4 = m_layout->findField("c4");
    const UniformField* c3 = m_layout->findField("c3");
    ASSERT_EQ(c4->matrixLayout, MatrixLayout::ColumnMajor);
    float m[16];
    for (int i = 0; i < 16; ++i) m[i] = float(i + 1);
    ASSERT_TRUE(cursor()["c4"].setFloats(m, 16).ok());
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_EQ(word(c4->offset + c * c4->matrixStride + 4 * r), m[4 * r + c]);
    float m3[9];
    for (int i = 0; i < 9; ++i) m3[i] = float(20 + i);
    ASSERT_TRUE(cursor()["c3"].setFloats(m3, 9).ok());
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(word(c3->offset + c * c3->matrixStride + 4 * r), m3[3 * r + c]);
}

TEST_F(BlockCursorWrites, ArraysOfScalarsAtTheArrayStride) {
    makeBlock("Everything");
    const float w[3] = {0.5f, 1.5f, 2.5f};
    ASSERT_TRUE(cursor()["weights"].setFloats(w, 3).ok());
    const UniformField* f = m_layout->findField("weights");
    EXPECT_EQ(f->arrayStride, 16u);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(word(f->offset + i * 16), w[i]);
    ASSERT_TRUE(cursor()["weights"][2].set(9.0f).ok());
    EXPECT_EQ(word(f->offset + 32), 9.0f);
}

TEST_F(BlockCursorWrites, WholeStructsAndArraysBySetBytes) {
    makeBlock("Everything");
    struct DirectionalMirror {  // std140: float3 + float, float3 + padding
        float direction[3];
        float intensity;
        float color[3];
        float pad;
    } light{{0, -1, 0}, 3.0f, {1, 0.5f, 0.25f}, 0};
    ASSERT_TRUE(cursor()["lights"]["tail"].setBytes(&light, sizeof light).ok());
    EXPECT_EQ(word(offsetOf("lights.tail.intensity")), 3.0f);
    EXPECT_EQ(word(offsetOf("lights.tail.color") + 4), 0.5f);

    float weights[12] = {};
    weights[0] = 4, weights[4] = 5, weights[8] = 6;
    ASSERT_TRUE(cursor()["weights"].setBytes(weights, sizeof weights).ok());
    EXPECT_EQ(word(offsetOf("weights[2]")), 6.0f);
}

TEST_F(BlockCursorWrites, ResourcesReachTheirSlotElements) {
    makeBlock("Everything");
    auto first = texture("first");
    auto second = texture("second");
    ASSERT_TRUE(cursor()["items"][0]["tex"].setTexture(first).ok());
    ASSERT_TRUE(cursor()["items"][1]["tex"].setTexture(second).ok());
    const uint32_t tex = slotOf("items.tex");
    EXPECT_EQ(m_block->binding(tex, 0).texture, first);
    EXPECT_EQ(m_block->binding(tex, 1).texture, second);
    EXPECT_EQ(cursor()["items"][1]["tex"].element(), 1u);

    auto sampler = m_device.createSampler({});
    ASSERT_TRUE(sampler.ok());
    ASSERT_TRUE(cursor()["samp"].setSampler(sampler.value()).ok());
    EXPECT_EQ(m_block->binding(slotOf("samp")).sampler, sampler.value());

    auto buffer = m_device.createBuffer({64, rhi::BufferUsage::Storage, rhi::MemoryLocation::DeviceLocal, "data"});
    ASSERT_TRUE(buffer.ok());
    ASSERT_TRUE(cursor()["data"].setStorageBuffer(buffer.value()).ok());
    EXPECT_EQ(m_block->binding(slotOf("data")).buffer, buffer.value());
}

TEST_F(BlockCursorWrites, NestedArraysOfResourcesFlattenOutermostFirst) {
    makeBlock("Holder");
    const uint32_t slot = slotOf("cells.layers");
    ASSERT_EQ(m_layout->slots[slot].count, 6u);
    auto t = texture("t");
    ASSERT_TRUE(cursor()["cells"][2]["layers"][1].setTexture(t).ok());
    EXPECT_EQ(cursor()["cells"][2]["layers"][1].element(), 5u);
    EXPECT_EQ(m_block->binding(slot, 5).texture, t);
    EXPECT_EQ(m_block->binding(slot, 4).texture, nullptr);
    ASSERT_TRUE(cursor()["cells"][1]["layers"][0].setTexture(t).ok());
    EXPECT_EQ(m_block->binding(slot, 2).texture, t);
}

TEST_F(BlockCursorWrites, EnumsConstantBuffersAndNestedBlocks) {
    makeBlock("Holder");
    ASSERT_TRUE(cursor()["mode"].set(2).ok());  // an enum is its 32-bit int
    EXPECT_EQ(word<int32_t>(offsetOf("mode")), 2);
    auto buffer = m_device.createBuffer({32, rhi::BufferUsage::Uniform, rhi::MemoryLocation::DeviceLocal, "sun"});
    ASSERT_TRUE(buffer.ok()) << buffer.message();
    ASSERT_TRUE(cursor()["sun"].setUniformBuffer(buffer.value()).ok());
    EXPECT_EQ(m_block->binding(slotOf("sun")).buffer, buffer.value());
    Status intoBuffer = cursor()["sun"]["intensity"].set(1.0f);
    EXPECT_NE(intoBuffer.message().find("Holder.sun: is a ConstantBuffer"), std::string::npos) << intoBuffer.message();
    Status intoChild = cursor()["child"]["intensity"].set(1.0f);
    EXPECT_NE(intoChild.message().find("Holder.child: is a nested ParameterBlock"), std::string::npos)
        << intoChild.message();
    ASSERT_EQ(m_layout->children.size(), 1u);
}

TEST_F(BlockCursorWrites, AGenericBlockByPath) {
    makeBlock("LightPair<LightArray<PointLight, 2>, DirectionalLight>");
    EXPECT_EQ(cursor().path(), "LightPair<LightArray<PointLight,2>,DirectionalLight>");
    const float p[3] = {1, 2, 3};
    BlockCursor light = cursor()["head"]["lights"][1];  // resolved once, written many times
    ASSERT_TRUE(light["position"].setFloats(p, 3).ok());
    ASSERT_TRUE(cursor()["head"]["count"].set(2).ok());
    EXPECT_EQ(light.offset(), offsetOf("head.lights[1]"));
    EXPECT_EQ(word(offsetOf("head.lights[1].position") + 8), 3.0f);
    EXPECT_EQ(word<int32_t>(offsetOf("head.count")), 2);

    // The resolved cursor writes a second block of the same layout, and refuses a block of another.
    rhi::Ref<rhi::ParameterBlock> first = m_block;
    const compiler::layout::BlockBindingLayout* firstLayout = m_layout;
    makeBlock("LightPair<LightArray<PointLight, 2>, DirectionalLight>");
    ASSERT_TRUE(light.on(*m_block)["position"].setFloats(p, 3).ok());
    EXPECT_EQ(word(offsetOf("head.lights[1].position") + 4), 2.0f);
    makeBlock("Holder");
    Status other = BlockCursor(*first, *firstLayout)["tail"].on(*m_block)["intensity"].set(1.0f);
    EXPECT_NE(other.message().find("was not made from this layout"), std::string::npos) << other.message();
}

}  // namespace
}  // namespace facet::test
