// rhi/reflect: a reflected block layout becomes the BlockLayoutDesc with the same numbers, field for field, and
// what the RHI cannot express yet is an error naming the slot.
#include <gtest/gtest.h>

#include "facet/rhi/reflect/ReflectedLayout.h"

namespace facet::rhi {
namespace {

namespace layout = compiler::layout;

layout::SlotLayout slot(std::string name, layout::SlotKind kind, uint32_t vkBinding, uint32_t glIndex) {
    layout::SlotLayout s;
    s.name = std::move(name);
    s.kind = kind;
    s.vkBinding = vkBinding;
    s.glIndex = glIndex;
    return s;
}

TEST(ReflectedLayout, CopiesEveryNumber) {
    layout::BlockBindingLayout block;
    block.name = "Material";
    block.uniformSize = 48;
    block.uniformVkBinding = 0;
    block.slots.push_back(slot("albedo", layout::SlotKind::SampledTexture, 1, 0));
    block.slots.back().textureShape = layout::TextureShape::Texture2D;
    block.slots.back().count = 3;
    block.slots.push_back(slot("sampler", layout::SlotKind::Sampler, 2, 0));
    block.slots.back().comparison = true;
    block.slots.push_back(slot("colors", layout::SlotKind::StorageBuffer, 3, 1));
    block.slots.back().writable = true;
    block.slots.push_back(slot("env", layout::SlotKind::SampledTexture, 4, 0));
    block.slots.back().textureShape = layout::TextureShape::TextureCube;
    block.slots.push_back(slot("params", layout::SlotKind::UniformBuffer, 5, 1));
    block.combinedPairs.push_back({0, 2, 1, 0, 4});
    block.combinedPairs.push_back({3, 0, layout::CombinedPair::kNoSampler, 0, 5});

    Result<BlockLayoutDesc> converted = reflect::toBlockLayoutDesc(block);
    ASSERT_TRUE(converted.ok()) << converted.message();
    const BlockLayoutDesc& desc = converted.value();
    EXPECT_EQ(desc.name, "Material");
    EXPECT_EQ(desc.uniformSize, 48u);
    ASSERT_EQ(desc.slots.size(), 5u);
    EXPECT_EQ(desc.slots[0].kind, SlotKind::SampledTexture);
    EXPECT_EQ(desc.slots[0].count, 3u);
    EXPECT_EQ(desc.slots[0].vkBinding, 1u);
    EXPECT_EQ(desc.slots[1].kind, SlotKind::Sampler);
    EXPECT_TRUE(desc.slots[1].comparison);
    EXPECT_EQ(desc.slots[2].kind, SlotKind::StorageBuffer);
    EXPECT_TRUE(desc.slots[2].writable);
    EXPECT_EQ(desc.slots[2].glIndex, 1u);
    EXPECT_EQ(desc.slots[3].textureType, TextureType::TextureCube);
    EXPECT_EQ(desc.slots[4].kind, SlotKind::UniformBuffer);
    EXPECT_EQ(desc.slots[4].vkBinding, 5u);
    ASSERT_EQ(desc.combinedPairs.size(), 2u);
    EXPECT_EQ(desc.combinedPairs[0].textureElement, 2u);
    EXPECT_EQ(desc.combinedPairs[0].glUnit, 4u);
    EXPECT_EQ(desc.combinedPairs[1].samplerSlot, CombinedPair::kNoSampler);
    EXPECT_TRUE(validateBlockLayoutDesc(desc).ok()) << validateBlockLayoutDesc(desc).message();
}

TEST(ReflectedLayout, UnsupportedTextureShapeNamesTheSlot) {
    layout::BlockBindingLayout block;
    block.name = "Volume";
    block.slots.push_back(slot("density", layout::SlotKind::SampledTexture, 1, 0));
    block.slots.back().textureShape = layout::TextureShape::Texture3D;
    Result<BlockLayoutDesc> converted = reflect::toBlockLayoutDesc(block);
    ASSERT_FALSE(converted.ok());
    EXPECT_NE(converted.message().find("'density'"), std::string::npos) << converted.message();
}

TEST(ReflectedLayout, ProgramBlocksInOrder) {
    layout::ProgramBindingLayout program;
    for (const char* name : {"$Globals", "gView", "gMaterial"}) {
        layout::ProgramBlock block;
        block.parameterName = name;
        block.layout.name = name;
        program.blocks.push_back(block);
    }
    program.blocks[2].layout.slots.push_back(slot("bad", layout::SlotKind::StorageImage, 1, 0));
    program.blocks[2].layout.slots.back().textureShape = layout::TextureShape::Texture1D;
    Result<std::vector<BlockLayoutDesc>> all = reflect::toBlockLayoutDescs(program);
    ASSERT_FALSE(all.ok());
    EXPECT_NE(all.message().find("parameter 'gMaterial'"), std::string::npos) << all.message();
    program.blocks[2].layout.slots.clear();
    all = reflect::toBlockLayoutDescs(program);
    ASSERT_TRUE(all.ok()) << all.message();
    ASSERT_EQ(all.value().size(), 3u);
    EXPECT_EQ(all.value()[1].name, "gView");
}

}  // namespace
}  // namespace facet::rhi
