// facetc's command line: every flag of the front-end and back-end issues, and clear errors for bad ones.
#include <gtest/gtest.h>

#include "Options.h"

namespace facet::compiler::driver {
namespace {

TEST(FacetcOptions, AcceptsTheSlangcStyleFlags) {
    auto options = parseOptions({"shader.slang", "-I", "inc", "-Iother", "-D", "A=1", "-DB", "-target", "spirv",
                                 "-entry", "vsMain", "-stage", "vertex", "-entry", "fsMain", "-stage", "fragment",
                                 "-o", "out.spv", "-specialize", "TexturedLambertian,LightPair<PointLight,DirectionalLight>",
                                 "-reflection-json", "r.json", "--emit=ast"});
    ASSERT_TRUE(options.ok()) << options.message();
    const Options& o = options.value();
    EXPECT_EQ(o.inputFile, "shader.slang");
    EXPECT_EQ(o.includePaths, (std::vector<std::string>{"inc", "other"}));
    ASSERT_EQ(o.defines.size(), 2u);
    EXPECT_EQ(o.defines[1], (std::pair<std::string, std::string>{"B", "1"}));
    EXPECT_EQ(o.target, Target::Spirv);
    ASSERT_EQ(o.entryPoints.size(), 2u);
    EXPECT_EQ(o.entryPoints[1].name, "fsMain");
    EXPECT_EQ(o.entryPoints[1].stage, "fragment");
    EXPECT_EQ(o.specializationArguments,
              (std::vector<std::string>{"TexturedLambertian", "LightPair<PointLight,DirectionalLight>"}));
    EXPECT_EQ(o.emit, EmitKind::Ast);
    EXPECT_EQ(o.outputFile, "out.spv");
}

TEST(FacetcOptions, BadInputIsAnErrorWithAMessage) {
    auto message = [](std::vector<std::string> args) { return parseOptions(args).message(); };
    EXPECT_EQ(message({"a.slang", "-target", "dxil"}),
              "unknown target 'dxil' (expected spirv, spirv-asm, glsl-vk or glsl-gl)");
    EXPECT_EQ(message({"a.slang", "-o"}), "option -o needs a value");
    EXPECT_EQ(message({"a.slang", "--frobnicate"}), "unknown option '--frobnicate' (facetc --help lists them)");
    EXPECT_EQ(message({}), "no input file");
    EXPECT_EQ(message({"a.slang", "b.slang"}), "more than one input file: 'a.slang' and 'b.slang'");
    EXPECT_EQ(message({"a.slang", "-stage", "compute"}), "-stage compute has no -entry before it");
    EXPECT_EQ(message({"a.slang", "-stage", "geometry"}), "unknown stage 'geometry' (expected vertex, fragment or compute)");
}

TEST(FacetcOptions, SpecializationArgumentsSplitAtTopLevelCommas) {
    EXPECT_EQ(splitTopLevelCommas("A, B<C, D<E,F>>, G"), (std::vector<std::string>{"A", "B<C, D<E,F>>", "G"}));
    EXPECT_EQ(splitTopLevelCommas("LightArray<PointLight, 16>"), (std::vector<std::string>{"LightArray<PointLight, 16>"}));
}

}  // namespace
}  // namespace facet::compiler::driver
