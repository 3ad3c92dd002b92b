// The //TEST_INPUT parser of facet-run: every accepted form, the words it stores, and errors that name the
// file, line and column of what they refuse.
#include <gtest/gtest.h>

#include <cstring>

#include "RunOptions.h"
#include "TestCommand.h"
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
    EXPECT_EQ(d.inputs[0].value.kind, Kind::Texture);
    EXPECT_TRUE(d.inputs[0].value.texture.writable);
    EXPECT_EQ(d.inputs[0].name, "outputTexture");
    EXPECT_EQ(d.inputs[0].value.texture.format, "R32Uint");
    EXPECT_EQ(d.inputs[0].value.texture.size, 4u);
    EXPECT_EQ(d.inputs[0].value.texture.content, TextureContent::Zero);
    EXPECT_EQ(d.inputs[1].value.texture.format, "");  // the element type's format
    EXPECT_EQ(d.inputs[1].value.texture.content, TextureContent::One);
}

TEST(Directives, SampledTexturesAndSamplers) {
    TestDirectives d = parseOk(
        "//TEST_INPUT: Texture2D(size=8, content=chessboard, mipMaps=2, format=R32_FLOAT):name=t\n"
        "//TEST_INPUT: TextureCube(content=gradient, arrayLength=2):name=c\n"
        "//TEST_INPUT: Texture3D(size=2, depth):name=v\n"
        "//TEST_INPUT: Sampler:name=s\n"
        "//TEST_INPUT: set cs = Sampler(depthCompare)\n"
        "//TEST_INPUT: Sampler(filteringMode=point):name=p\n");
    ASSERT_EQ(d.inputs.size(), 6u);
    EXPECT_TRUE(d.inputs[5].value.pointFiltering);
    EXPECT_FALSE(d.inputs[3].value.pointFiltering);
    const TextureInput& t = d.inputs[0].value.texture;
    EXPECT_EQ(t.dimension, 2u);
    EXPECT_EQ(t.size, 8u);
    EXPECT_EQ(t.mipMaps, 2u);
    EXPECT_EQ(t.content, TextureContent::ChessBoard);
    EXPECT_EQ(t.format, "R32_FLOAT");
    EXPECT_FALSE(t.writable);
    EXPECT_TRUE(d.inputs[1].value.texture.cube);
    EXPECT_EQ(d.inputs[1].value.texture.size, 4u);  // Slang's default size
    EXPECT_EQ(d.inputs[1].value.texture.arrayLength, 2u);
    EXPECT_EQ(d.inputs[1].value.texture.content, TextureContent::Gradient);
    EXPECT_EQ(d.inputs[2].value.texture.dimension, 3u);
    EXPECT_TRUE(d.inputs[2].value.texture.depth);
    EXPECT_EQ(d.inputs[3].value.kind, Kind::Sampler);
    EXPECT_FALSE(d.inputs[3].value.depthCompare);
    EXPECT_TRUE(d.inputs[4].value.depthCompare);
}

TEST(Directives, NamedFieldsArraysAndTrailingSemicolon) {
    TestDirectives d = parseOk("//TEST_INPUT:set gCb = new{ values: [ new MyImpl{ val: 1 }, 2 ], scale: 2.5 };\n");
    ASSERT_EQ(d.inputs.size(), 1u);
    const InputValue& v = d.inputs[0].value;
    EXPECT_EQ(v.kind, Kind::Object);
    EXPECT_EQ(v.typeName, "");
    ASSERT_EQ(v.fields.size(), 2u);
    EXPECT_EQ(v.fields[0].fieldName, "values");
    EXPECT_EQ(v.fields[0].kind, Kind::Array);
    ASSERT_EQ(v.fields[0].fields.size(), 2u);
    EXPECT_EQ(v.fields[0].fields[0].typeName, "MyImpl");
    EXPECT_EQ(v.fields[0].fields[0].fields[0].fieldName, "val");
    EXPECT_EQ(v.fields[1].fieldName, "scale");
    EXPECT_EQ(v.fields[1].words, std::vector<uint32_t>{0x40200000u});
    EXPECT_EQ(parseOk("//TEST_INPUT: set gCount = 4;\n").inputs[0].value.words, std::vector<uint32_t>{4});
}

TEST(Directives, HierarchicalBeginEnd) {
    TestDirectives d = parseOk(
        "//TEST_INPUT: begin_object(type=Params):name=gParams\n"
        "//TEST_INPUT: uniform(data=[5]):name=count\n"
        "//TEST_INPUT: begin_array:name=values\n"
        "//TEST_INPUT: uniform(data=[10])\n"
        "//TEST_INPUT: end\n"
        "//TEST_INPUT: end\n");
    ASSERT_EQ(d.inputs.size(), 1u);
    EXPECT_EQ(d.inputs[0].name, "gParams");
    EXPECT_EQ(d.inputs[0].value.typeName, "Params");
    ASSERT_EQ(d.inputs[0].value.fields.size(), 2u);
    EXPECT_EQ(d.inputs[0].value.fields[0].fieldName, "count");
    EXPECT_EQ(d.inputs[0].value.fields[1].kind, Kind::Array);
    EXPECT_EQ(d.inputs[0].value.fields[1].fieldName, "values");
    EXPECT_EQ(d.inputs[0].value.fields[1].fields.size(), 1u);
    EXPECT_NE(parseError("//TEST_INPUT: end\n").find("'end' without a begin_object"), std::string::npos);
}

TEST(Directives, SpecializationArgumentsAndConformances) {
    TestDirectives d = parseOk(
        "//TEST_INPUT: globalSpecializationArg MyImpl\n"
        "//TEST_INPUT: globalExistentialType Pair< int, 3 >\n"
        "//TEST_INPUT: entryPointSpecializationArg Other\n"
        "//TEST_INPUT: type MoreImpl\n"
        "//TEST_INPUT: type_conformance Impl:IFoo = 3\n"
        "//TEST_INPUT: type_conformance B : IFoo\n");
    ASSERT_EQ(d.globalSpecializationArgs.size(), 2u);
    EXPECT_EQ(d.globalSpecializationArgs[0].typeExpression, "MyImpl");
    EXPECT_EQ(d.globalSpecializationArgs[1].typeExpression, "Pair<int,3>");
    ASSERT_EQ(d.entryPointSpecializationArgs.size(), 2u);
    EXPECT_EQ(d.entryPointSpecializationArgs[1].typeExpression, "MoreImpl");
    ASSERT_EQ(d.conformances.size(), 2u);
    EXPECT_EQ(d.conformances[0].derivedType, "Impl");
    EXPECT_EQ(d.conformances[0].baseType, "IFoo");
    EXPECT_EQ(d.conformances[0].id, 3);
    EXPECT_EQ(d.conformances[1].id, -1);
}

TEST(Directives, TestCommandLines) {
    TestDirectives d = parseOk(
        "//TEST(compute, vulkan):COMPARE_COMPUTE_EX(filecheck-buffer=BUF):-vk -compute -shaderobj -Xslang "
        "-matrix-layout-column-major\n"
        "//TEST(compute):COMPARE_COMPUTE:-cpu -output-using-type\n"
        "//TEST_DISABLED:COMPARE_COMPUTE:-dx12\n");
    ASSERT_EQ(d.commands.size(), 2u);
    EXPECT_EQ(d.commands[0].categories, "compute, vulkan");
    EXPECT_EQ(d.commands[0].command, "COMPARE_COMPUTE_EX");
    EXPECT_EQ(d.commands[0].commandArguments, "filecheck-buffer=BUF");
    EXPECT_EQ(d.commands[0].options.size(), 5u);
    const TestCommandLine* chosen = chooseTestCommand(d.commands, facet::rhi::Backend::GlEgl);
    ASSERT_EQ(chosen, &d.commands[0]);  // no -gl line: the -vk one
    facet::Result<HarnessSettings> settings = harnessSettingsOf(*chosen);
    ASSERT_TRUE(settings.ok()) << settings.error().message;
    EXPECT_EQ(settings.value().fileCheckPrefix, "BUF");
    EXPECT_EQ(settings.value().compilerArguments, std::vector<std::string>{"-matrix-layout-column-major"});
    facet::Result<HarnessSettings> typed = harnessSettingsOf(d.commands[1]);
    ASSERT_TRUE(typed.ok());
    EXPECT_TRUE(typed.value().outputUsingType);
    TestDirectives bad = parseOk("//TEST:COMPARE_COMPUTE:-vk -frobnicate\n");
    facet::Result<HarnessSettings> unknown = harnessSettingsOf(bad.commands[0]);
    ASSERT_FALSE(unknown.ok());
    EXPECT_NE(unknown.error().message.find("t.slang:1:1: error: //TEST:COMPARE_COMPUTE: unknown option '-frobnicate'"),
              std::string::npos)
        << unknown.error().message;
}

TEST(DirectiveErrors, TextureOptions) {
    EXPECT_NE(parseError("//TEST_INPUT: RWTexture2D(size=4, sampleCount=four):name=t\n").find("multisampled"),
              std::string::npos);
    EXPECT_NE(parseError("//TEST_INPUT: RWTexture2D(size=0):name=t\n").find("needs size=N"), std::string::npos);
    EXPECT_NE(parseError("//TEST_INPUT: RWTexture2D(size=4, content=random):name=t\n").find("zero, one, chessboard"),
              std::string::npos);
    EXPECT_NE(parseError("//TEST_INPUT: Texture2D(size=4, filter=point):name=t\n").find("unknown option 'filter'"),
              std::string::npos);
}

TEST(DirectiveErrors, UnsupportedKindIsNamedWithItsLocation) {
    std::string message = parseError("\n//TEST_INPUT:RWTextureBuffer(size=4):name=t\n");
    EXPECT_NE(message.find("t.slang:2:14: error: the TEST_INPUT form 'RWTextureBuffer' of Slang's harness is not "
                           "supported"),
              std::string::npos)
        << message;
    message = parseError("//TEST_INPUT: Frobnicator(size=4):name=t\n");
    EXPECT_NE(message.find("t.slang:1:15: error: unknown TEST_INPUT kind 'Frobnicator'"), std::string::npos) << message;
}

TEST(DirectiveErrors, UnsupportedValueInObjectForm) {
    std::string message = parseError("//TEST_INPUT: set s = ubuffer(random(float, 32))\n");
    EXPECT_NE(message.find("t.slang:1:31: error: ubuffer option 'random(...)'"), std::string::npos) << message;
}

TEST(DirectiveErrors, UnsupportedOptionAndFlag) {
    EXPECT_NE(parseError("//TEST_INPUT:ubuffer(data=[1], format=R32):name=b\n").find("ubuffer option 'format'"),
              std::string::npos);
    EXPECT_NE(
        parseError("//TEST_INPUT:ubuffer(data=[1]):out,name=b,bind=3\n").find("unknown TEST_INPUT flag 'bind'"),
        std::string::npos);
    EXPECT_NE(parseError("//TEST_INPUT:cbuffer(data=[1], stride=4):name=b\n").find("unknown option 'stride'"),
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

TEST(DirectiveErrors, HalfLiteralsAndUnstructuredCounts) {
    EXPECT_NE(parseError("//TEST_INPUT:ubuffer(data=[1.0h]):name=b\n").find("half literals are not supported"),
              std::string::npos);
    EXPECT_EQ(parseOk("//TEST_INPUT:ubuffer(data=[1 2], stride=0):name=b\n").inputs[0].value.stride, 0u);
    EXPECT_NE(parseError("//TEST_INPUT:ubuffer(stride=0, count=4):name=b\n").find("count=N needs a stride"),
              std::string::npos);
    EXPECT_NE(parseError("//TEST_INPUT: Sampler(filteringMode=cubic):name=s\n").find("point or linear"),
              std::string::npos);
}

TEST(DirectiveErrors, StrideAndCountAreChecked) {
    EXPECT_NE(parseError("//TEST_INPUT:ubuffer(data=[1], stride=6):name=b\n").find("multiple of 4"), std::string::npos);
    // Data words are raw (as in Slang's harness): not a whole number of strides is no error.
    EXPECT_EQ(parseOk("//TEST_INPUT:ubuffer(data=[1 2 3], stride=8):name=b\n").inputs[0].value.words.size(), 3u);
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

TEST(RunOptionsParsing, CompilerOptionsAsFacetcTakesThem) {
    // Options facet-run does not own go through facetc's table: flags, options with values, the input file.
    Result<RunOptions> options = parseRunOptions(
        {"-matrix-layout-column-major", "-warnings-disable", "114", "t.slang", "-specialize", "Impl", "-O2"});
    ASSERT_TRUE(options.ok()) << options.message();
    EXPECT_EQ(options.value().inputFile, "t.slang");
    Result<CompilerSettings> settings = compilerSettings(options.value().compilerArguments);
    ASSERT_TRUE(settings.ok()) << settings.message();
    EXPECT_TRUE(settings.value().columnMajor);
    EXPECT_EQ(settings.value().disabledWarnings, std::vector<int>{114});
    EXPECT_EQ(settings.value().specializationArguments, std::vector<std::string>{"Impl"});
    EXPECT_NE(parseRunOptions({"-target", "spirv", "t.slang"}).message().find("-target chooses facetc's outputs"),
              std::string::npos);
    // Slang's warning ids and code-generation choices change no result: dropped, with notes.
    Result<CompilerSettings> dropped =
        compilerSettings({"-Wno-41016", "-capability", "spirv_1_5", "-emit-spirv-directly", "t.slang"});
    ASSERT_TRUE(dropped.ok()) << dropped.message();
    EXPECT_EQ(dropped.value().notes.size(), 3u);
    EXPECT_FALSE(compilerSettings({"-fvk-use-scalar-layout", "t.slang"}).ok());  // changes layouts: refused
}

TEST(RunOptionsParsing, HarnessOptionsAsSlangsTestsPassThem) {
    Result<RunOptions> options = parseRunOptions({"-vk", "-compute", "-shaderobj", "-output-using-type", "-Xslang",
                                                  "-matrix-layout-column-major", "-compute-dispatch", "2,3,1",
                                                  "-profile", "sm_6_0", "t.slang"});
    ASSERT_TRUE(options.ok()) << options.message();
    EXPECT_TRUE(options.value().harness.outputUsingType);
    EXPECT_EQ(options.value().harness.compilerArguments, std::vector<std::string>{"-matrix-layout-column-major"});
    EXPECT_EQ(options.value().harness.dispatch, (std::array<uint32_t, 3>{2, 3, 1}));
    EXPECT_EQ(options.value().inputFile, "t.slang");
    EXPECT_NE(parseRunOptions({"-graphics", "t.slang"}).message().find("compute programs only"), std::string::npos);
    EXPECT_NE(parseRunOptions({"-compute-dispatch", "2,0,1", "t.slang"}).message().find("three positive numbers"),
              std::string::npos);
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
