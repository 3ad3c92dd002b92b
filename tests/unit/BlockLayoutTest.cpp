// BlockLayout: the default mapping rule, description validation, and content deduplication.
#include <gtest/gtest.h>

#include "NullDevice.h"

namespace facet::test {
namespace {

using namespace rhi;

TEST(BlockLayoutBuilder, AssignsBindingsByTheMappingRule) {
    BlockLayoutDesc desc = BlockLayoutBuilder("Material", 48)
                               .texture("albedo")
                               .texture("normal")
                               .sampler("samp")
                               .uniformBuffer("extra")
                               .storageBuffer("lights", false)
                               .storageImage("out")
                               .combined("env", TextureType::TextureCube)
                               .pair("albedo", "samp")
                               .pair("normal", "samp")
                               .build();
    ASSERT_EQ(desc.slots.size(), 7u);
    EXPECT_EQ(desc.uniformVkBinding, 0u);
    for (uint32_t i = 0; i < 7; ++i) EXPECT_EQ(desc.slots[i].vkBinding, i + 1) << desc.slots[i].name;
    EXPECT_EQ(desc.slots[3].glIndex, 1u);  // UBO index 0 is the block's own uniform data
    EXPECT_EQ(desc.slots[4].glIndex, 0u);  // first SSBO
    EXPECT_EQ(desc.slots[5].glIndex, 0u);  // first image unit
    EXPECT_EQ(desc.slots[6].glIndex, 0u);  // first texture unit: the combined slot came before the pairs
    ASSERT_EQ(desc.combinedPairs.size(), 2u);
    EXPECT_EQ(desc.combinedPairs[0].glUnit, 1u);
    EXPECT_EQ(desc.combinedPairs[1].glUnit, 2u);
    EXPECT_EQ(desc.combinedPairs[1].textureSlot, 1u);
    EXPECT_EQ(desc.combinedPairs[1].samplerSlot, 2u);
    EXPECT_TRUE(validateBlockLayoutDesc(desc).ok()) << validateBlockLayoutDesc(desc).message();

    NullDevice device;
    auto layout = device.createBlockLayout(desc);
    ASSERT_TRUE(layout.ok()) << layout.message();
    EXPECT_EQ(layout.value()->glRangeSize(GlBindingClass::UniformBuffer), 2u);
    EXPECT_EQ(layout.value()->glRangeSize(GlBindingClass::TextureUnit), 3u);
    EXPECT_EQ(layout.value()->glRangeSize(GlBindingClass::StorageBuffer), 1u);
    EXPECT_EQ(layout.value()->glRangeSize(GlBindingClass::ImageUnit), 1u);
    EXPECT_EQ(layout.value()->elementCount(SlotKind::SampledTexture), 2u);
}

TEST(BlockLayoutBuilder, NoUniformDataTakesNoUboIndex) {
    BlockLayoutDesc desc = BlockLayoutBuilder("Textures").uniformBuffer("cb").build();
    EXPECT_EQ(desc.slots[0].glIndex, 0u);
    EXPECT_EQ(desc.slots[0].vkBinding, 1u);  // Vulkan binding 0 stays reserved for uniform data
}

TEST(BlockLayoutValidation, RejectsInconsistentDescriptions) {
    auto messageOf = [](const BlockLayoutDesc& d) { return validateBlockLayoutDesc(d).message(); };
    BlockLayoutDesc twoNames = BlockLayoutBuilder("B").texture("t").texture("t").build();
    EXPECT_NE(messageOf(twoNames).find("two slots are named 't'"), std::string::npos) << messageOf(twoNames);

    BlockLayoutDesc sameBinding = BlockLayoutBuilder("B").texture("a").texture("b").build();
    sameBinding.slots[1].vkBinding = sameBinding.slots[0].vkBinding;
    EXPECT_NE(messageOf(sameBinding).find("reuses Vulkan binding 1"), std::string::npos) << messageOf(sameBinding);

    BlockLayoutDesc badPair = BlockLayoutBuilder("B").texture("a").sampler("s").pair("s", "a").build();
    EXPECT_NE(messageOf(badPair).find("which is not a texture slot"), std::string::npos) << messageOf(badPair);

    BlockLayoutDesc unknownPair = BlockLayoutBuilder("B").texture("a").pair("a", "nosuch").build();
    EXPECT_NE(messageOf(unknownPair).find("which is not a sampler slot"), std::string::npos);

    BlockLayoutDesc oddSize = BlockLayoutBuilder("B", 20).build();
    EXPECT_NE(messageOf(oddSize).find("not a multiple of 16"), std::string::npos);

    BlockLayoutDesc overlap = BlockLayoutBuilder("B").storageBuffer("a", true, 2).storageBuffer("b").build();
    overlap.slots[1].glIndex = 1;
    EXPECT_NE(messageOf(overlap).find("overlaps another slot's GL binding 1"), std::string::npos);
}

TEST(BlockLayoutDedup, EqualDescriptionsShareOneLayout) {
    NullDevice device;
    BlockLayoutDesc desc = BlockLayoutBuilder("Camera", 64).build();
    auto a = device.createBlockLayout(desc);
    auto b = device.createBlockLayout(desc);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a.value(), b.value());
    EXPECT_EQ(hashBlockLayoutDesc(desc), hashBlockLayoutDesc(BlockLayoutBuilder("Camera", 64).build()));

    auto different = device.createBlockLayout(BlockLayoutBuilder("Camera", 80).build());
    ASSERT_TRUE(different.ok());
    EXPECT_NE(different.value(), a.value());

    // Once nobody holds a layout, an equal description creates a fresh one (the cache holds weak references).
    std::weak_ptr<BlockLayout> weak = a.value();
    a = makeError("released");
    b = makeError("released");
    EXPECT_TRUE(weak.expired());
    auto fresh = device.createBlockLayout(desc);
    ASSERT_TRUE(fresh.ok());
}

TEST(BlockLayoutDedup, DeviceLimitsAreChecked) {
    NullDevice device;
    auto tooBig = device.createBlockLayout(BlockLayoutBuilder("Huge", 1u << 20).build());
    ASSERT_FALSE(tooBig.ok());
    EXPECT_NE(tooBig.message().find("exceed the device limit of 65536"), std::string::npos) << tooBig.message();
}

TEST(ProgramGlBases, BlocksAreLaidEndToEndPerClass) {
    NullDevice device;
    auto frame = device.createBlockLayout(BlockLayoutBuilder("Frame", 16).texture("t").sampler("s").pair("t", "s").build());
    auto material = device.createBlockLayout(
        BlockLayoutBuilder("Material", 32).storageBuffer("b").texture("t").sampler("s").pair("t", "s").pair("t", "").build());
    ASSERT_TRUE(frame.ok() && material.ok());
    ProgramDesc desc;
    desc.label = "p";
    ShaderStageDesc vs;
    vs.spirv = {0x07230203u};
    desc.stages = {vs};
    desc.blocks = {frame.value(), material.value(), frame.value()};
    auto program = device.createProgram(desc);
    ASSERT_TRUE(program.ok()) << program.message();
    const ShaderProgram& p = *program.value();
    EXPECT_EQ(p.glBase(0, GlBindingClass::UniformBuffer), 0u);
    EXPECT_EQ(p.glBase(1, GlBindingClass::UniformBuffer), 1u);
    EXPECT_EQ(p.glBase(2, GlBindingClass::UniformBuffer), 2u);
    EXPECT_EQ(p.glBase(1, GlBindingClass::TextureUnit), 1u);
    EXPECT_EQ(p.glBase(2, GlBindingClass::TextureUnit), 3u);
    EXPECT_EQ(p.glBase(2, GlBindingClass::StorageBuffer), 1u);
}

}  // namespace
}  // namespace facet::test
