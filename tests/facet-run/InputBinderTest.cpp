// facet-run's binder on hand-built reflected layouts (the shape layoutProgram produces; docs/layout.md): where
// each directive's words land, how names resolve ($Globals fields, cbuffer members, ParameterBlock paths), and
// the errors for what does not fit.
#include <gtest/gtest.h>

#include <cstring>

#include "InputBinder.h"
#include "TestDirectives.h"
#include "UniformPath.h"

namespace facet::run {
namespace {

using namespace compiler::layout;

TypeLayout scalar(std::string name, uint32_t offset) {
    TypeLayout node;
    node.name = std::move(name);
    node.kind = LayoutKind::Scalar;
    node.offset = offset;
    node.size = node.alignment = 4;
    node.hasData = true;
    return node;
}

TypeLayout vector2(std::string name, uint32_t offset) {
    TypeLayout node = scalar(std::move(name), offset);
    node.kind = LayoutKind::Vector;
    node.size = node.alignment = 8;
    return node;
}

TypeLayout array(std::string name, uint32_t offset, TypeLayout element, uint32_t count, uint32_t stride) {
    TypeLayout node;
    node.name = std::move(name);
    node.kind = LayoutKind::Array;
    node.offset = offset;
    node.arrayCount = count;
    node.arrayStride = stride;
    node.size = count * stride;
    node.alignment = 16;
    node.hasData = true;
    element.name.clear();
    element.offset = 0;
    node.element.push_back(std::move(element));
    return node;
}

TypeLayout structOf(std::string name, std::vector<TypeLayout> fields, uint32_t size) {
    TypeLayout node;
    node.name = std::move(name);
    node.kind = LayoutKind::Struct;
    node.size = size;
    node.alignment = 16;
    node.hasData = size > 0;
    for (const TypeLayout& f : fields) node.hasResources |= f.hasResources;
    node.fields = std::move(fields);
    return node;
}

TypeLayout storageBuffer(std::string name, uint32_t elementSize) {
    TypeLayout node;
    node.name = std::move(name);
    node.kind = LayoutKind::Resource;
    node.resourceClass = ResourceClass::StorageBuffer;
    node.writable = true;
    node.hasResources = true;
    TypeLayout element = scalar("", 0);
    element.size = elementSize;
    node.element.push_back(element);
    return node;
}

TypeLayout cbuffer(std::string name, TypeLayout members) {
    TypeLayout node;
    node.name = std::move(name);
    node.kind = LayoutKind::ConstantBuffer;
    node.hasResources = true;
    node.element.push_back(std::move(members));
    return node;
}

SlotLayout slot(std::string name, SlotKind kind, const TypeLayout& resource, uint32_t vkBinding) {
    SlotLayout s;
    s.name = std::move(name);
    s.kind = kind;
    s.resource = resource;
    s.vkBinding = vkBinding;
    return s;
}

/// uniform int gScale; cbuffer Params { int gA; int gB; }; RWStructuredBuffer<int> outputBuffer;
/// ParameterBlock<Block> gBlock, Block = { int count; float2 weights[2]; RWStructuredBuffer<int> buf; }
ProgramBindingLayout exampleProgram() {
    ProgramBindingLayout program;
    ProgramBlock globals;
    globals.parameterName = kLooseBlockName;
    globals.loose = true;
    TypeLayout params = cbuffer("Params", structOf("", {scalar("gA", 0), scalar("gB", 4)}, 8));
    TypeLayout output = storageBuffer("outputBuffer", 4);
    globals.layout.name = kLooseBlockName;
    globals.layout.uniformSize = 16;
    globals.layout.data = structOf(kLooseBlockName, {scalar("gScale", 0), params, output}, 16);
    globals.layout.slots = {slot("Params", SlotKind::UniformBuffer, params, 1),
                            slot("outputBuffer", SlotKind::StorageBuffer, output, 2)};
    program.blocks.push_back(globals);

    ProgramBlock block;
    block.parameterName = "gBlock";
    block.vkSet = 1;
    TypeLayout buf = storageBuffer("buf", 4);
    block.layout.name = "Block";
    block.layout.uniformSize = 48;
    block.layout.data = structOf("", {scalar("count", 0), array("weights", 16, vector2("", 0), 2, 16), buf}, 48);
    block.layout.slots = {slot("buf", SlotKind::StorageBuffer, buf, 1)};
    program.blocks.push_back(block);
    return program;
}

InputDirective directive(const std::string& text) {
    Result<InputDirective> parsed = parseInputDirective(text, {"t.slang", 1, 14});
    EXPECT_TRUE(parsed.ok()) << parsed.message();
    return parsed.ok() ? parsed.value() : InputDirective{};
}

uint32_t wordAt(const std::vector<uint8_t>& bytes, uint32_t offset) {
    uint32_t word;
    std::memcpy(&word, bytes.data() + offset, 4);
    return word;
}

class InputBinderTest : public ::testing::Test {
protected:
    ProgramBindingLayout m_program = exampleProgram();
    InputBinder m_binder{m_program};

    void applyOk(const std::string& text) {
        Status status = m_binder.apply(directive(text));
        ASSERT_TRUE(status.ok()) << status.message();
    }
    std::string applyError(const std::string& text) {
        Status status = m_binder.apply(directive(text));
        EXPECT_FALSE(status.ok()) << "accepted: " << text;
        return status.message();
    }
};

TEST_F(InputBinderTest, StorageBufferBySlotNameAndOutputOrder) {
    applyOk("ubuffer(data=[1 2 3], stride=4):out,name=outputBuffer");
    const SlotContents& contents = m_binder.blocks()[0].slots[1][0];
    EXPECT_TRUE(contents.set);
    EXPECT_TRUE(contents.output);
    EXPECT_EQ(contents.words, (std::vector<uint32_t>{1, 2, 3}));
    ASSERT_EQ(m_binder.outputs().size(), 1u);
    EXPECT_EQ(m_binder.outputs()[0].block, 0u);
    EXPECT_EQ(m_binder.outputs()[0].slot, 1u);
    EXPECT_EQ(m_binder.outputs()[0].name, "outputBuffer");
}

TEST_F(InputBinderTest, LooseUniformAndCbufferMembers) {
    applyOk("uniform(data=[7]):name=gScale");
    EXPECT_EQ(wordAt(m_binder.blocks()[0].uniformData, 0), 7u);
    applyOk("uniform(data=[9]):name=gB");  // a cbuffer member, found by its own name
    const SlotContents& params = m_binder.blocks()[0].slots[0][0];
    EXPECT_TRUE(params.set);
    ASSERT_EQ(params.words.size(), 4u);  // one 16-byte row at least
    EXPECT_EQ(params.words[1], 9u);
    applyOk("cbuffer(data=[5 6]):name=Params");
    EXPECT_EQ(params.words[0], 5u);
    EXPECT_EQ(params.words[1], 6u);
}

TEST_F(InputBinderTest, ParameterBlockObjectFillsDataAndSlots) {
    applyOk("set gBlock = new Block{ 3, { {1.0, 2.0}, {3.0, 4.0} }, out ubuffer(data=[0 0], stride=4) }");
    const BlockContents& block = m_binder.blocks()[1];
    EXPECT_EQ(wordAt(block.uniformData, 0), 3u);
    EXPECT_EQ(wordAt(block.uniformData, 16), 0x3F800000u);
    EXPECT_EQ(wordAt(block.uniformData, 20), 0x40000000u);
    EXPECT_EQ(wordAt(block.uniformData, 32), 0x40400000u);
    EXPECT_EQ(wordAt(block.uniformData, 36), 0x40800000u);
    EXPECT_TRUE(block.slots[0][0].set);
    ASSERT_EQ(m_binder.outputs().size(), 1u);
    EXPECT_EQ(m_binder.outputs()[0].name, "gBlock.buf");
}

TEST_F(InputBinderTest, NamedFieldsAndShortArrays) {
    // Slang's harness: `name: value` fills that field (any subset, in any order); [...] fills the first elements.
    applyOk("set gBlock = new { buf: ubuffer(data=[5], stride=4), weights: [ { 1.0, 2.0 } ], count: 7 }");
    const std::vector<uint8_t>& data = m_binder.blocks()[1].uniformData;
    EXPECT_EQ(wordAt(data, 0), 7u);
    EXPECT_EQ(wordAt(data, 16), 0x3F800000u);
    EXPECT_EQ(wordAt(data, 20), 0x40000000u);
    EXPECT_EQ(wordAt(data, 32), 0u);  // weights[1] keeps zero
    EXPECT_EQ(m_binder.blocks()[1].slots[0][0].words, std::vector<uint32_t>{5});
    EXPECT_NE(applyError("set gBlock = new { nope: 1 }").find("has no field 'nope'"), std::string::npos);
    EXPECT_NE(applyError("set gBlock.weights = [ {1.0, 2.0}, {1.0, 2.0}, {1.0, 2.0} ]").find("3 elements"),
              std::string::npos);
}

TEST_F(InputBinderTest, FieldPathIntoParameterBlock) {
    applyOk("uniform(data=[1.5 2.5]):name=gBlock.weights[1]");
    EXPECT_EQ(wordAt(m_binder.blocks()[1].uniformData, 32), 0x3FC00000u);
    EXPECT_EQ(wordAt(m_binder.blocks()[1].uniformData, 36), 0x40200000u);
    applyOk("uniform(data=[7.0]):name=gBlock.weights[0].y");  // one component of a vector
    EXPECT_EQ(wordAt(m_binder.blocks()[1].uniformData, 20), 0x40E00000u);
    EXPECT_NE(applyError("uniform(data=[1.0 2.0]):name=gBlock.weights[0].y").find("size mismatch"), std::string::npos);
    EXPECT_NE(applyError("uniform(data=[1.0]):name=gBlock.weights[0].z").find("has no field 'z'"), std::string::npos);
    applyOk("cbuffer(data=[4]):name=gBlock");  // raw words from the block's first byte
    EXPECT_EQ(wordAt(m_binder.blocks()[1].uniformData, 0), 4u);
}

TEST_F(InputBinderTest, CompletenessNamesTheMissingSlot) {
    applyOk("ubuffer(data=[1], stride=4):out,name=outputBuffer");
    applyOk("uniform(data=[1]):name=gA");
    Status missing = m_binder.checkComplete();
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.message().find("'buf'"), std::string::npos) << missing.message();
    EXPECT_NE(missing.message().find("has no //TEST_INPUT"), std::string::npos) << missing.message();
    applyOk("set gBlock.buf = ubuffer(data=[1], stride=4)");
    EXPECT_TRUE(m_binder.checkComplete().ok()) << m_binder.checkComplete().message();
}

TEST_F(InputBinderTest, Errors) {
    EXPECT_NE(applyError("ubuffer(data=[1]):name=nothing").find("unknown name 'nothing'"), std::string::npos);
    EXPECT_NE(applyError("ubuffer(data=[1]):name=nothing").find("gScale, Params, gA, gB, outputBuffer, gBlock"),
              std::string::npos);
    EXPECT_NE(applyError("uniform(data=[1 2]):name=gScale").find("size mismatch: 2 words (8 bytes)"),
              std::string::npos);
    EXPECT_NE(applyError("uniform(data=[1]):name=gBlock.weights[2]").find("index 2 is out of range"),
              std::string::npos);
    EXPECT_NE(applyError("uniform(data=[1]):name=gBlock.nope").find("has no field 'nope'"), std::string::npos);
    EXPECT_NE(applyError("ubuffer(data=[1]):name=gScale").find("is not a storage buffer"), std::string::npos);
    EXPECT_NE(applyError("set gBlock = new Block{ 1 }").find("size mismatch: 1 values"), std::string::npos);
    EXPECT_NE(applyError("uniform(data=[1]):name=outputBuffer").find("holds no plain data"), std::string::npos);
    std::string located = applyError("set gBlock = new Block{ 1, { {1.0, 2.0}, {3.0} }, ubuffer(data=[1]) }");
    EXPECT_NE(located.find("t.slang:1:"), std::string::npos) << located;
    applyOk("ubuffer(data=[1], stride=4):name=outputBuffer");
    EXPECT_NE(applyError("ubuffer(data=[1], stride=4):name=outputBuffer").find("twice"), std::string::npos);
}

TEST(FieldPath, SegmentsAndErrors) {
    Result<std::vector<PathSegment>> path = parseFieldPath("gScene.lights[3].position");
    ASSERT_TRUE(path.ok()) << path.message();
    ASSERT_EQ(path.value().size(), 4u);
    EXPECT_EQ(path.value()[0].field, "gScene");
    EXPECT_TRUE(path.value()[2].isIndex());
    EXPECT_EQ(path.value()[2].index, 3u);
    EXPECT_EQ(pathText(path.value()), "gScene.lights[3].position");
    EXPECT_EQ(pathText(path.value(), 1), "lights[3].position");
    EXPECT_EQ(parseFieldPath("m[1][2]").value().size(), 3u);
    EXPECT_FALSE(parseFieldPath("").ok());
    EXPECT_FALSE(parseFieldPath("[1]").ok());
    EXPECT_FALSE(parseFieldPath("a[x]").ok());
    EXPECT_FALSE(parseFieldPath("a[1").ok());
    EXPECT_FALSE(parseFieldPath("a..b").ok());
    EXPECT_FALSE(parseFieldPath(".a").ok());
}

TEST(InputBinderWidths, LiteralsFillFieldsAtTheirWidth) {
    // uniform half h; uniform half2 v; uniform double d; as a loose block with the types' widths.
    compiler::ast::TypeContext types;
    auto field = [](std::string name, uint32_t offset, uint32_t size, compiler::ast::Type* type, LayoutKind kind) {
        TypeLayout node;
        node.name = std::move(name);
        node.kind = kind;
        node.offset = offset;
        node.size = node.alignment = size;
        node.hasData = true;
        node.type = type;
        return node;
    };
    ProgramBindingLayout program;
    ProgramBlock globals;
    globals.parameterName = kLooseBlockName;
    globals.loose = true;
    globals.layout.name = kLooseBlockName;
    globals.layout.uniformSize = 16;
    globals.layout.data = structOf(
        kLooseBlockName,
        {field("h", 0, 2, types.scalar(compiler::ast::ScalarKind::Half), LayoutKind::Scalar),
         field("v", 4, 4, types.vector(compiler::ast::ScalarKind::Half, 2), LayoutKind::Vector),
         field("d", 8, 8, types.scalar(compiler::ast::ScalarKind::Double), LayoutKind::Scalar)},
        16);
    program.blocks.push_back(globals);
    InputBinder binder(program);
    ASSERT_TRUE(binder.apply(directive("set h = 0x3C00")).ok());
    Status vector = binder.apply(directive("set v = { 0x4000, 0x4200 }"));
    ASSERT_TRUE(vector.ok()) << vector.message();
    ASSERT_TRUE(binder.apply(directive("set d = 0.1")).ok());
    const std::vector<uint8_t>& data = binder.blocks()[0].uniformData;
    EXPECT_EQ(wordAt(data, 0) & 0xFFFF, 0x3C00u);
    EXPECT_EQ(wordAt(data, 4), 0x42004000u);
    double d;
    std::memcpy(&d, data.data() + 8, 8);
    EXPECT_EQ(d, 0.1);  // the double nearest 0.1, not a float widened
    Status floating = binder.apply(directive("set h = 1.5"));
    ASSERT_FALSE(floating.ok());
    EXPECT_NE(floating.message().find("takes its bits as an integer"), std::string::npos) << floating.message();
    Status wide = binder.apply(directive("set h = 0x10000"));
    ASSERT_FALSE(wide.ok());
    EXPECT_NE(wide.message().find("does not fit"), std::string::npos) << wide.message();
}

}  // namespace
}  // namespace facet::run
