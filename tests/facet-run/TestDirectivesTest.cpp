// The //TEST_INPUT parser of facet-run: every accepted form, the words it stores, and errors that name the
// file, line and column of what they refuse.
#include <gtest/gtest.h>

#include <cstring>

#include "RunOptions.h"
#include "TestDirectives.h"

namespace facet::run {
namespace {

using Kind = InputValue::Kind;

uint32_t floatBits(float value) {
    uint32_t bits;
    std::memcpy(&bits, &value, 4);
    return bits;
}

TestDirectives parseOk(std::string_view source) {
    Result<TestDirectives> parsed = parseTestDirectives("t.slang", source);
    EXPECT_TRUE(parsed.ok()) << parsed.message();
    return parsed.ok() ? parsed.value() : TestDirectives{};
}

std::string parseError(std::string_view source) {
    Result<TestDirectives> parsed = parseTestDirectives("t.slang", source);
    EXPECT_FALSE(parsed.ok()) << "parsed without an error: " << source;
    return parsed.message();
}

TEST(DataWords, IntegersFloatsAndHex) {
    EXPECT_EQ(parseDataWord("0").value(), 0u);
    EXPECT_EQ(parseDataWord("42").value(), 42u);
    EXPECT_EQ(parseDataWord("-1").value(), 0xFFFFFFFFu);
    EXPECT_EQ(parseDataWord("-2147483648").value(), 0x80000000u);
    EXPECT_EQ(parseDataWord("4294967295").value(), 0xFFFFFFFFu);
    EXPECT_EQ(parseDataWord("0x3F800000").value(), 0x3F800000u);
    EXPECT_EQ(parseDataWord("1.0").value(), 0x3F800000u);
    EXPECT_EQ(parseDataWord("-2.5").value(), floatBits(-2.5f));
    EXPECT_EQ(parseDataWord("1e3").value(), floatBits(1000.0f));
    EXPECT_EQ(parseDataWord("0.5f").value(), floatBits(0.5f));
    EXPECT_EQ(parseDataWord(".25").value(), floatBits(0.25f));
}

TEST(DataWords, RefusesWhatIsNotAWord) {
    EXPECT_FALSE(parseDataWord("").ok());
    EXPECT_FALSE(parseDataWord("abc").ok());
    EXPECT_FALSE(parseDataWord("4294967296").ok());
    EXPECT_FALSE(parseDataWord("-2147483649").ok());
    EXPECT_FALSE(parseDataWord("1.0.0").ok());
    EXPECT_FALSE(parseDataWord("0x").ok());
    EXPECT_NE(parseDataWord("12q").message().find("'12q'"), std::string::npos);
}

TEST(Directives, ClassicStorageBuffer) {
    TestDirectives d = parseOk("//TEST_INPUT:ubuffer(data=[0 1 2 3], stride=4):out,name=outputBuffer\n");
    ASSERT_EQ(d.inputs.size(), 1u);
    const InputDirective& input = d.inputs[0];
    EXPECT_EQ(input.name, "outputBuffer");
    EXPECT_EQ(input.value.kind, Kind::StorageBuffer);
    EXPECT_TRUE(input.value.output);
    EXPECT_EQ(input.value.stride, 4u);
    EXPECT_EQ(input.value.words, (std::vector<uint32_t>{0, 1, 2, 3}));
    EXPECT_EQ(input.location.line, 1u);
    EXPECT_EQ(input.location.column, 14u);  // just after "//TEST_INPUT:"
}

TEST(Directives, OlderNameSyntaxAndDefaults) {
    TestDirectives d = parseOk("  //TEST_INPUT:ubuffer(data=[1.0 -1]):name gInput\n");
    ASSERT_EQ(d.inputs.size(), 1u);
    EXPECT_EQ(d.inputs[0].name, "gInput");
    EXPECT_FALSE(d.inputs[0].value.output);
    EXPECT_EQ(d.inputs[0].value.stride, 4u);
    EXPECT_EQ(d.inputs[0].value.words, (std::vector<uint32_t>{0x3F800000u, 0xFFFFFFFFu}));
}

TEST(Directives, CountPadsWithZeros) {
    TestDirectives d = parseOk("//TEST_INPUT:ubuffer(data=[7], stride=8, count=3):out,name=b\n");
    ASSERT_EQ(d.inputs.size(), 1u);
    EXPECT_EQ(d.inputs[0].value.words, (std::vector<uint32_t>{7, 0, 0, 0, 0, 0}));
}

TEST(Directives, ConstantBufferAndUniformPath) {
    TestDirectives d = parseOk(
        "// a comment line\n"
        "//TEST_INPUT:cbuffer(data=[1 2 3 4]):name=Params\n"
        "//TEST_INPUT:uniform(data=[5 6]):name=gBlock.items[1].count\n");
    ASSERT_EQ(d.inputs.size(), 2u);
    EXPECT_EQ(d.inputs[0].value.kind, Kind::UniformBlock);
    EXPECT_EQ(d.inputs[0].name, "Params");
    EXPECT_EQ(d.inputs[0].value.words.size(), 4u);
    EXPECT_EQ(d.inputs[1].value.kind, Kind::UniformWords);
    EXPECT_EQ(d.inputs[1].name, "gBlock.items[1].count");
    EXPECT_EQ(d.inputs[1].location.line, 3u);
}

TEST(Directives, SetFormBuffer) {
    TestDirectives d = parseOk("//TEST_INPUT: set outputBuffer = out ubuffer(data=[0 0 0 0], stride=4)\n");
    ASSERT_EQ(d.inputs.size(), 1u);
    EXPECT_EQ(d.inputs[0].name, "outputBuffer");
    EXPECT_EQ(d.inputs[0].value.kind, Kind::StorageBuffer);
    EXPECT_TRUE(d.inputs[0].value.output);
}

TEST(Directives, SetFormObjectWithNestedValues) {
    TestDirectives d = parseOk(
        "//TEST_INPUT: set gParams = new Params{ 3, 1.5, ubuffer(data=[1 2], stride=4), new Inner{ -2 }, {4, 5} }\n");
    ASSERT_EQ(d.inputs.size(), 1u);
    const InputValue& object = d.inputs[0].value;
    EXPECT_EQ(object.kind, Kind::Object);
    EXPECT_EQ(object.typeName, "Params");
    ASSERT_EQ(object.fields.size(), 5u);
    EXPECT_EQ(object.fields[0].kind, Kind::UniformWords);
    EXPECT_EQ(object.fields[0].words, (std::vector<uint32_t>{3}));
    EXPECT_EQ(object.fields[1].words, (std::vector<uint32_t>{0x3FC00000u}));
    EXPECT_EQ(object.fields[2].kind, Kind::StorageBuffer);
    EXPECT_FALSE(object.fields[2].output);
    EXPECT_EQ(object.fields[3].typeName, "Inner");
    ASSERT_EQ(object.fields[3].fields.size(), 1u);
    EXPECT_EQ(object.fields[3].fields[0].words, (std::vector<uint32_t>{0xFFFFFFFEu}));
    EXPECT_EQ(object.fields[4].kind, Kind::Object);
    EXPECT_TRUE(object.fields[4].typeName.empty());
    EXPECT_EQ(object.fields[4].fields.size(), 2u);
}

TEST(Directives, GenericTypeNames) {
    TestDirectives d = parseOk("//TEST_INPUT: set gPair = new Pair<Foo, Bar<4> >{ 1, 2 }\n");
    ASSERT_EQ(d.inputs.size(), 1u);
    EXPECT_EQ(d.inputs[0].value.typeName, "Pair<Foo, Bar<4>>");
    EXPECT_EQ(d.inputs[0].value.fields.size(), 2u);
}

TEST(Directives, EmptyObjectAndOutInsideObject) {
    TestDirectives d = parseOk("//TEST_INPUT: set b = new Holder{ out ubuffer(data=[9], stride=4), new Empty{} }\n");
    ASSERT_EQ(d.inputs[0].value.fields.size(), 2u);
    EXPECT_TRUE(d.inputs[0].value.fields[0].output);
    EXPECT_TRUE(d.inputs[0].value.fields[1].fields.empty());
}

TEST(Directives, IgnoresTestCommandsAndOtherComments) {
    TestDirectives d = parseOk(
        "//TEST(compute):COMPARE_COMPUTE_EX:-slang -compute -shaderobj\n"
        "//TEST_DISABLED:SIMPLE:-target glsl\n"
        "// TEST_INPUT in prose does not count\n"
        "int x;\n");
    EXPECT_TRUE(d.inputs.empty());
}

TEST(Directives, CarriageReturnsAreIgnored) {
    TestDirectives d = parseOk("//TEST_INPUT:ubuffer(data=[1], stride=4):out,name=o\r\nint x;\r\n");
    ASSERT_EQ(d.inputs.size(), 1u);
    EXPECT_EQ(d.inputs[0].name, "o");
}

TEST(Directives, StorageTexturesWithSlangsOptions) {
    TestDirectives d = parseOk(
        "//TEST_INPUT: RWTexture2D(format=R32Uint, size=4, content = zero, mipMaps = 1):name outputTexture\n"
        "//TEST_INPUT: RWTexture2D(size=8, content=one):name=weights\n");
    ASSERT_EQ(d.inputs.size(), 2u);
    EXPECT_EQ(d.inputs[0].value.kind, Kind::StorageTexture);
    EXPECT_EQ(d.inputs[0].name, "outputTexture");
    EXPECT_EQ(d.inputs[0].value.textureFormat, "R32Uint");
    EXPECT_EQ(d.inputs[0].value.textureSize, 4u);
    EXPECT_FALSE(d.inputs[0].value.contentOne);
    EXPECT_EQ(d.inputs[1].value.textureFormat, "");  // the element type's format
    EXPECT_TRUE(d.inputs[1].value.contentOne);
}

TEST(DirectiveErrors, StorageTextureOptions) {
    EXPECT_NE(parseError("//TEST_INPUT: RWTexture2D(size=4, mipMaps=3):name=t\n").find("one mip level"), std::string::npos);
    EXPECT_NE(parseError("//TEST_INPUT: RWTexture2D(size=4, arrayLength=2):name=t\n").find("unsupported option 'arrayLength'"),
              std::string::npos);
    EXPECT_NE(parseError("//TEST_INPUT: RWTexture2D(format=R32Uint):name=t\n").find("needs size=N"), std::string::npos);
    EXPECT_NE(parseError("//TEST_INPUT: RWTexture2D(size=4, content=random):name=t\n").find("zero or one"),
              std::string::npos);
}

TEST(DirectiveErrors, UnsupportedKindIsNamedWithItsLocation) {
    std::string message = parseError("\n//TEST_INPUT:Texture2D(size=4, content=one):name=t\n");
    EXPECT_NE(message.find("t.slang:2:14: error: unsupported TEST_INPUT kind 'Texture2D'"), std::string::npos)
        << message;
}

TEST(DirectiveErrors, UnsupportedValueInObjectForm) {
    std::string message = parseError("//TEST_INPUT: set s = Sampler\n");
    EXPECT_NE(message.find("t.slang:1:23: error: unsupported TEST_INPUT value 'Sampler'"), std::string::npos)
        << message;
}

TEST(DirectiveErrors, UnsupportedOptionAndFlag) {
    EXPECT_NE(parseError("//TEST_INPUT:ubuffer(data=[1], format=R32):name=b\n").find("unsupported option 'format'"),
              std::string::npos);
    EXPECT_NE(
        parseError("//TEST_INPUT:ubuffer(data=[1]):out,name=b,bind=3\n").find("unsupported TEST_INPUT flag 'bind'"),
        std::string::npos);
    EXPECT_NE(parseError("//TEST_INPUT:cbuffer(data=[1], stride=4):name=b\n").find("unsupported option 'stride'"),
              std::string::npos);
}

TEST(DirectiveErrors, BadWordHasItsColumn) {
    std::string message = parseError("//TEST_INPUT:ubuffer(data=[1 2 zz 4]):name=b\n");
    EXPECT_NE(message.find("t.slang:1:32: error: 'zz' is not a number"), std::string::npos) << message;
}

TEST(DirectiveErrors, MalformedText) {
    EXPECT_NE(parseError("//TEST_INPUT:ubuffer(data=[1 2):name=b\n").find("expected a data word"), std::string::npos);
    EXPECT_NE(parseError("//TEST_INPUT:ubuffer(data=[1]\n").find("no closing ')'"), std::string::npos);
    EXPECT_NE(parseError("//TEST_INPUT:ubuffer(data=[1]):out\n").find("has no name="), std::string::npos);
    EXPECT_NE(parseError("//TEST_INPUTubuffer(data=[1]):name=b\n").find("expected ':' after //TEST_INPUT"),
              std::string::npos);
    EXPECT_NE(parseError("//TEST_INPUT: set = ubuffer(data=[1])\n").find("expected a parameter name"),
              std::string::npos);
    EXPECT_NE(parseError("//TEST_INPUT: set b = new T{ 1, 2\n").find("no closing '}'"), std::string::npos);
    EXPECT_NE(parseError("//TEST_INPUT: set b = new T{ 1 } extra\n").find("unexpected text"), std::string::npos);
    EXPECT_NE(parseError("//TEST_INPUT:cbuffer(data=[1]):out,name=b\n").find("only a ubuffer can be 'out'"),
              std::string::npos);
    EXPECT_NE(parseError("//TEST_INPUT: set b = out new T{}\n").find("'out' applies to a ubuffer"), std::string::npos);
}

TEST(DirectiveErrors, StrideAndCountAreChecked) {
    EXPECT_NE(parseError("//TEST_INPUT:ubuffer(data=[1], stride=6):name=b\n").find("multiple of 4"), std::string::npos);
    EXPECT_NE(parseError("//TEST_INPUT:ubuffer(data=[1 2 3], stride=8):name=b\n").find("whole number of 8-byte"),
              std::string::npos);
    EXPECT_NE(parseError("//TEST_INPUT:ubuffer(data=[1 2 3], count=2):name=b\n").find("do not fit"), std::string::npos);
}

TEST(DirectiveErrors, DeepNestingIsRefusedNotRecursedWithoutBound) {
    std::string text = "//TEST_INPUT: set b = ";
    for (int i = 0; i < 100; ++i) text += "{";
    std::string message = parseError(text + "\n");
    EXPECT_NE(message.find("nested more than"), std::string::npos) << message;
}

TEST(RunOptionsParsing, BackendsEntryIncludesAndDefines) {
    Result<RunOptions> options =
        parseRunOptions({"-gl", "-entry", "main2", "-I", "mods", "-Iinc", "-DFOO", "-D", "BAR=3", "t.slang"});
    ASSERT_TRUE(options.ok()) << options.message();
    EXPECT_EQ(options.value().backend, rhi::Backend::GlEgl);
    EXPECT_EQ(options.value().entryPoint, "main2");
    EXPECT_EQ(options.value().searchPaths, (std::vector<std::string>{"mods", "inc"}));
    ASSERT_EQ(options.value().defines.size(), 2u);
    EXPECT_EQ(options.value().defines[0], (std::pair<std::string, std::string>{"FOO", "1"}));
    EXPECT_EQ(options.value().defines[1], (std::pair<std::string, std::string>{"BAR", "3"}));
    EXPECT_EQ(options.value().inputFile, "t.slang");
    EXPECT_TRUE(options.value().validation);

    EXPECT_EQ(parseRunOptions({"--backend", "gl-osmesa", "a.slang"}).value().backend, rhi::Backend::GlOsmesa);
    EXPECT_EQ(parseRunOptions({"--backend=vulkan", "-gl", "-vk", "a.slang"}).value().backend, rhi::Backend::Vulkan);
    EXPECT_EQ(parseRunOptions({"a.slang"}).value().entryPoint, "computeMain");
    EXPECT_TRUE(parseRunOptions({"--help"}).value().help);
}

TEST(RunOptionsParsing, Errors) {
    EXPECT_NE(parseRunOptions({"--backend", "metal", "a"}).message().find("unknown backend 'metal'"),
              std::string::npos);
    EXPECT_NE(parseRunOptions({"-entry"}).message().find("needs a value"), std::string::npos);
    EXPECT_NE(parseRunOptions({"-x", "a"}).message().find("unknown option '-x'"), std::string::npos);
    EXPECT_NE(parseRunOptions({"a", "b"}).message().find("more than one input file"), std::string::npos);
    EXPECT_NE(parseRunOptions({}).message().find("no input file"), std::string::npos);
}

}  // namespace
}  // namespace facet::run
