// facetc's command line as slangc users write it: every flag, slangc's pairing rules, and one clear error for
// each bad or conflicting use. (tests/compiler/driver/cli runs the real binary.)
#include <gtest/gtest.h>

#include "Options.h"

namespace facet::compiler::driver {
namespace {

Options parsed(std::vector<std::string> args) {
    auto options = parseOptions(args);
    EXPECT_TRUE(options.ok()) << options.message();
    return options.ok() ? options.value() : Options{};
}

std::string message(std::vector<std::string> args) { return parseOptions(args).message(); }

TEST(FacetcOptions, AcceptsTheSlangcStyleFlags) {
    const Options o = parsed({"shader.slang", "-I", "inc", "-Iother", "-D", "A=1", "-DB", "-target", "spirv",
                              "-entry", "vsMain", "-stage", "vertex", "-o", "v.spv", "-entry", "fsMain", "-stage",
                              "pixel", "-o", "f.spv", "-specialize", "TexturedLambertian,LightPair<PointLight,"
                              "DirectionalLight>", "-specialize", "4", "-reflection-json", "r.json"});
    EXPECT_EQ(o.inputFiles, (std::vector<std::string>{"shader.slang"}));
    EXPECT_EQ(o.includePaths, (std::vector<std::string>{"inc", "other"}));
    ASSERT_EQ(o.defines.size(), 2u);
    EXPECT_EQ(o.defines[0], (std::pair<std::string, std::string>{"A", "1"}));
    EXPECT_EQ(o.defines[1], (std::pair<std::string, std::string>{"B", ""}));  // slangc: defined as empty
    EXPECT_EQ(o.target, Target::Spirv);
    ASSERT_EQ(o.entryPoints.size(), 2u);
    EXPECT_EQ(o.entryPoints[0].outputFile, "v.spv");
    EXPECT_EQ(o.entryPoints[1].name, "fsMain");
    EXPECT_EQ(o.entryPoints[1].stage, "fragment");  // pixel is fragment
    EXPECT_EQ(o.entryPoints[1].outputFile, "f.spv");
    EXPECT_EQ(o.specializationArguments,
              (std::vector<std::string>{"TexturedLambertian", "LightPair<PointLight,DirectionalLight>", "4"}));
    EXPECT_EQ(o.reflectionJsonFile, "r.json");
}

TEST(FacetcOptions, TargetsAndStagesUnderSlangcNames) {
    EXPECT_EQ(parsed({"a.slang", "-target", "glsl"}).target, Target::GlslVulkan);
    EXPECT_EQ(parsed({"a.slang", "-target", "glsl-vk"}).target, Target::GlslVulkan);
    EXPECT_EQ(parsed({"a.slang", "-target", "glsl-gl"}).target, Target::GlslGl);
    EXPECT_EQ(parsed({"a.slang", "-target", "spirv-assembly"}).target, Target::SpirvAsm);
    EXPECT_EQ(parsed({"a.slang", "--target=spirv-asm"}).target, Target::SpirvAsm);
}

TEST(FacetcOptions, OneEntryTakesItsStageAndOutputFromEitherSide) {
    for (const auto& args : std::vector<std::vector<std::string>>{
             {"a.slang", "-stage", "compute", "-entry", "main", "-o", "x.spv"},
             {"a.slang", "-o", "x.spv", "-entry", "main", "-stage", "compute"},
             {"a.slang", "-entry", "main", "-o", "x.spv", "-stage", "compute"}}) {
        const Options o = parsed(args);
        ASSERT_EQ(o.entryPoints.size(), 1u);
        EXPECT_EQ(o.entryPoints[0].name, "main");
        EXPECT_EQ(o.entryPoints[0].stage, "compute");
        EXPECT_EQ(o.entryPoints[0].outputFile, "x.spv");
    }
    // slangc: a -stage without -entry names `main`.
    const Options o = parsed({"a.slang", "-stage", "fragment"});
    ASSERT_EQ(o.entryPoints.size(), 1u);
    EXPECT_EQ(o.entryPoints[0].name, "main");
    // No -entry: every [shader] function; an -o is the program's.
    const Options all = parsed({"a.slang", "-target", "glsl", "-o", "out.glsl"});
    EXPECT_TRUE(all.entryPoints.empty());
    EXPECT_EQ(all.outputFile, "out.glsl");
}

TEST(FacetcOptions, SeveralInputsAndDoubleDash) {
    const Options o = parsed({"a.slang", "-I", "x", "--", "-strange.slang", "b.slang"});
    EXPECT_EQ(o.inputFiles, (std::vector<std::string>{"a.slang", "-strange.slang", "b.slang"}));
}

TEST(FacetcOptions, CodeGenerationOptions) {
    const Options o = parsed({"a.slang", "-O2", "-g", "-profile", "spirv_1_5", "-matrix-layout-column-major",
                              "-line-directive-mode", "none", "-depfile", "a.d", "-no-codegen",
                              "-warnings-as-errors", "319,E0114", "-warnings-disable", "0128", "-Wno-131"});
    EXPECT_EQ(o.optimizationLevel, 2);
    EXPECT_TRUE(o.debugInfo);
    EXPECT_FALSE(o.lineDirectives);
    EXPECT_EQ(o.spirvMinorVersion, 5);
    EXPECT_EQ(o.matrixLayout, MatrixLayoutOption::ColumnMajor);
    EXPECT_EQ(o.depfile, "a.d");
    EXPECT_TRUE(o.noCodegen);
    EXPECT_EQ(o.warningsAsErrorsCodes, (std::set<int>{114, 319}));
    EXPECT_EQ(o.disabledWarnings, (std::set<int>{128, 131}));
    EXPECT_TRUE(parsed({"a.slang", "-warnings-as-errors", "all"}).warningsAsErrors);
    EXPECT_EQ(parsed({"a.slang", "-O"}).optimizationLevel, 1);
    EXPECT_EQ(parsed({"a.slang", "-O0"}).optimizationLevel, 0);
    EXPECT_FALSE(parsed({"a.slang", "-g", "-g0"}).debugInfo);
    EXPECT_EQ(parsed({"a.slang", "-E"}).emit, EmitKind::Preprocessed);
    EXPECT_EQ(parsed({"a.slang", "-dump-ir"}).emit, EmitKind::Ir);
    EXPECT_EQ(parsed({"a.slang", "--emit=ast"}).emit, EmitKind::Ast);
}

TEST(FacetcOptions, ProfilesThatDoNotApplyWarn) {
    const Options sm = parsed({"a.slang", "-profile", "sm_6_5"});
    ASSERT_EQ(sm.warnings.size(), 1u);
    EXPECT_NE(sm.warnings[0].find("Direct3D shader model does not apply"), std::string::npos);
    const Options ps = parsed({"a.slang", "-profile", "ps_5_0", "-entry", "fs"});
    ASSERT_EQ(ps.entryPoints.size(), 1u);
    EXPECT_EQ(ps.entryPoints[0].stage, "fragment");
    EXPECT_TRUE(parsed({"a.slang", "-profile", "glsl_450"}).warnings.empty());
    EXPECT_EQ(parsed({"a.slang", "-profile", "glsl_330"}).warnings.size(), 1u);
}

TEST(FacetcOptions, BadInputIsAnErrorWithAMessage) {
    EXPECT_EQ(message({"a.slang", "-target", "dxil"}),
              "unknown target 'dxil' (expected spirv, spirv-asm, glsl, glsl-vk or glsl-gl)");
    EXPECT_EQ(message({"a.slang", "-o"}), "option -o needs a value (FILE)");
    EXPECT_EQ(message({}), "no input file");
    EXPECT_EQ(message({"a.slang", "-stage", "geometry"}), "unknown stage 'geometry' (expected vertex, fragment, pixel or compute)");
    EXPECT_EQ(message({"a.slang", "-O7"}), "unknown optimization level '-O7' (expected -O0, -O1, -O2 or -O3)");
    EXPECT_EQ(message({"a.slang", "-profile", "spirv_2_0"}).rfind("unknown profile 'spirv_2_0'", 0), 0u);
    EXPECT_EQ(message({"a.slang", "-warnings-disable", "x12"}),
              "-warnings-disable: 'x12' is not a diagnostic id (write 319, 0319 or E0319)");
    EXPECT_EQ(message({"a.slang", "-line-directive-mode", "fancy"}),
              "unknown -line-directive-mode 'fancy' (expected none, default, standard or glsl)");
    EXPECT_EQ(message({"a.slang", "-lang", "glsl"}), "-lang glsl: facetc reads Slang and HLSL only");
    EXPECT_EQ(message({"a.slang", "-no-codegen=1"}), "option -no-codegen takes no value");
}

TEST(FacetcOptions, UnknownOptionsListTheValidOnes) {
    std::string text = message({"a.slang", "--frobnicate"});
    EXPECT_EQ(text.rfind("unknown option '--frobnicate'; the options are: -I, -D, -target, -entry", 0), 0u) << text;
    EXPECT_NE(text.find("-matrix-layout-row-major"), std::string::npos);
}

TEST(FacetcOptions, ConflictingOptionsAreOneError) {
    EXPECT_EQ(message({"a.slang", "-matrix-layout-row-major", "-matrix-layout-column-major"}),
              "-matrix-layout-row-major and -matrix-layout-column-major conflict: give one");
    EXPECT_EQ(message({"a.slang", "-E", "-dump-ir"}), "two different --emit kinds (-E and -dump-ir are --emit kinds too)");
    EXPECT_EQ(message({"a.slang", "-target", "glsl", "-target", "spirv"}),
              "-target given twice (spirv after another target): facetc compiles for one target per run");
    EXPECT_EQ(message({"a.slang", "-entry", "a", "-stage", "vertex", "-stage", "fragment"}),
              "-entry a has two stages (vertex and fragment)");
    EXPECT_EQ(message({"a.slang", "-entry", "a", "-o", "x", "-o", "y"}), "-entry a has two -o files ('x' and 'y')");
    EXPECT_EQ(message({"a.slang", "-o", "x", "-entry", "a", "-entry", "b"}),
              "-o x comes before any -entry of several: each -o pairs with the -entry to its left");
    EXPECT_EQ(message({"a.slang", "-target", "glsl", "--emit=ast"}),
              "-target and --emit=ast conflict: the front-end emit kinds stop before code generation");
    EXPECT_EQ(message({"a.slang", "b.slang", "-E"}), "--emit=tokens, preprocessed and ast print one file: give one input");
    EXPECT_EQ(message({"a.slang", "-no-codegen", "-dump-ir"}),
              "-no-codegen and -dump-ir conflict: -no-codegen stops before the IR is printed");
}

TEST(FacetcOptions, SpecializationArgumentsSplitAtTopLevelCommas) {
    EXPECT_EQ(splitTopLevelCommas("A, B<C, D<E,F>>, G"), (std::vector<std::string>{"A", "B<C, D<E,F>>", "G"}));
    EXPECT_EQ(splitTopLevelCommas("LightArray<PointLight, 16>"), (std::vector<std::string>{"LightArray<PointLight, 16>"}));
}

}  // namespace
}  // namespace facet::compiler::driver
