// facetc as a process, the way build scripts written for slangc run it: one test per option and per error,
// each through the real binary, checking its exit code, its output and the files it writes.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "facet/glslang/GlslToSpirv.h"

namespace {

namespace fs = std::filesystem;

const fs::path kCli = fs::path(FACET_SOURCE_DIR) / "tests/compiler/driver/cli";

struct CliRun {
    int exitCode = -1;
    std::string out;
    std::string err;
};

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

/// A fresh folder per test for the files facetc writes.
fs::path scratch() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    fs::path dir = fs::path(FACET_TEST_OUTPUT_DIR) / "facetc-cli" / info->name();
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string quoted(const std::string& arg) {
    std::string out = "'";
    for (char c : arg) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

/// Runs facetc with `args` from `dir`; stdout and stderr are captured in files there.
CliRun facetc(const std::vector<std::string>& args, const fs::path& dir) {
    std::string command = "cd " + quoted(dir.string()) + " && " + quoted(FACETC_PATH);
    for (const std::string& a : args) command += " " + quoted(a);
    command += " >stdout.txt 2>stderr.txt";
    int status = std::system(command.c_str());
    CliRun run;
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.out = readText(dir / "stdout.txt");
    run.err = readText(dir / "stderr.txt");
    return run;
}

std::string shaders() { return (kCli / "shaders.slang").string(); }

std::vector<uint32_t> spirvWords(const fs::path& file) {
    std::string bytes = readText(file);
    std::vector<uint32_t> words(bytes.size() / 4);
    std::memcpy(words.data(), bytes.data(), words.size() * 4);
    return words;
}

/// A usage error: exit 2 and one line on stderr that names facetc, never a numbered language diagnostic.
void expectUsageError(const CliRun& run, const std::string& text) {
    EXPECT_EQ(run.exitCode, 2) << run.err;
    EXPECT_EQ(run.err.rfind("facetc: error: ", 0), 0u) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_NE(run.err.find(text), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find("E0002"), std::string::npos) << run.err;
}

TEST(FacetcCli, TargetGlslIsGlslForVulkan) {
    fs::path dir = scratch();
    CliRun glsl = facetc({shaders(), "-DSCALE=1.0", "-target", "glsl", "-entry", "fsMain"}, dir);
    CliRun vk = facetc({shaders(), "-DSCALE=1.0", "-target", "glsl-vk", "-entry", "fsMain"}, dir);
    ASSERT_EQ(glsl.exitCode, 0) << glsl.err;
    EXPECT_EQ(glsl.out, vk.out);
    EXPECT_EQ(glsl.out.rfind("#version 450\n", 0), 0u);
}

TEST(FacetcCli, StagePixelIsFragmentBeforeOrAfterEntry) {
    fs::path dir = scratch();
    // fsMain's [shader("pixel")] attribute, and -stage pixel on either side of the one -entry.
    CliRun before = facetc({shaders(), "-DSCALE=1.0", "-target", "glsl-gl", "-stage", "pixel", "-entry", "fsMain"}, dir);
    CliRun after = facetc({shaders(), "-DSCALE=1.0", "-target", "glsl-gl", "-entry", "fsMain", "-stage", "pixel"}, dir);
    ASSERT_EQ(before.exitCode, 0) << before.err;
    EXPECT_EQ(before.out, after.out);
    EXPECT_NE(before.out.find("out vec4"), std::string::npos) << before.out;  // a fragment output
}

TEST(FacetcCli, WithoutEntryEveryShaderFunctionIsCompiled) {
    CliRun run = facetc({shaders(), "-DSCALE=1.0", "-target", "glsl"}, scratch());
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_NE(run.out.find("// entry vsMain\n"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("// entry fsMain\n"), std::string::npos) << run.out;
}

TEST(FacetcCli, EachOutputPairsWithTheEntryToItsLeft) {
    fs::path dir = scratch();
    CliRun run = facetc({shaders(), "-DSCALE=1.0", "-target", "spirv", "-entry", "vsMain", "-stage", "vertex", "-o",
                      "v.spv", "-entry", "fsMain", "-stage", "fragment", "-o", "f.spv"}, dir);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    for (const char* file : {"v.spv", "f.spv"}) {
        std::vector<uint32_t> words = spirvWords(dir / file);
        ASSERT_GT(words.size(), 5u) << file;
        EXPECT_EQ(words[0], 0x07230203u);
        EXPECT_TRUE(facet::glsl::validateSpirv(words).ok()) << file;
    }
    auto vs = facet::glsl::disassembleSpirv(spirvWords(dir / "v.spv"));
    auto fs = facet::glsl::disassembleSpirv(spirvWords(dir / "f.spv"));
    ASSERT_TRUE(vs.ok() && fs.ok());
    EXPECT_NE(vs.value().find("OpEntryPoint Vertex"), std::string::npos);
    EXPECT_NE(fs.value().find("OpEntryPoint Fragment"), std::string::npos);
}

TEST(FacetcCli, SpecializeAppendsAndSplitsOverTheEntries) {
    fs::path dir = scratch();
    const std::string source = (kCli / "generic-entries.slang").string();
    // Slang's order: vsMain's argument, then fsMain's two; repeated -specialize appends.
    CliRun split = facetc({source, "-target", "glsl", "-specialize", "Half", "-specialize", "Twice,3"}, dir);
    CliRun joined = facetc({source, "-target", "glsl", "-specialize", "Half,Twice,3"}, dir);
    ASSERT_EQ(split.exitCode, 0) << split.err;
    EXPECT_EQ(split.out, joined.out);
    EXPECT_NE(split.out.find("Half_shade(v, "), std::string::npos) << split.out;  // vsMain with Half
    EXPECT_NE(split.out.find("Twice_shade(f, input_1.color) * vec3(3.0)"), std::string::npos) << split.out;  // fsMain<Twice, 3>
    CliRun missing = facetc({source, "-target", "glsl", "-specialize", "Half"}, dir);
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_NE(missing.err.find("error E0004: the program's entry points take 3 specialization argument(s) "
                               "(vsMain 1, fsMain 2), 1 given"),
              std::string::npos)
        << missing.err;
    CliRun bad = facetc({source, "-target", "glsl", "-specialize", "Half,Nothing,3"}, dir);
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.err.find("Nothing"), std::string::npos) << bad.err;
    EXPECT_EQ(bad.err.find("<unknown>"), std::string::npos) << bad.err;
}

TEST(FacetcCli, DefinesAreEmptyWithoutValueGluedOrSeparate) {
    fs::path dir = scratch();
    // -DSCALE defines SCALE as empty: `input.color * SCALE` no longer parses.
    CliRun empty = facetc({shaders(), "-DSCALE", "-target", "glsl", "-entry", "fsMain"}, dir);
    EXPECT_EQ(empty.exitCode, 1) << empty.out;
    CliRun glued = facetc({shaders(), "-DSCALE=4.0", "-target", "glsl", "-entry", "fsMain"}, dir);
    CliRun separate = facetc({shaders(), "-D", "SCALE=4.0", "-target", "glsl", "-entry", "fsMain"}, dir);
    ASSERT_EQ(glued.exitCode, 0) << glued.err;
    EXPECT_EQ(glued.out, separate.out);
    EXPECT_NE(glued.out.find("4.0"), std::string::npos) << glued.out;
}

TEST(FacetcCli, IncludePathsGluedOrSeparate) {
    fs::path dir = scratch();
    const std::string source = (kCli / "uses-include.slang").string();
    const std::string include = (kCli / "include").string();
    EXPECT_EQ(facetc({source}, dir).exitCode, 1);
    CliRun glued = facetc({source, "-I" + include, "-target", "glsl"}, dir);
    CliRun separate = facetc({source, "-I", include, "-target", "glsl"}, dir);
    ASSERT_EQ(glued.exitCode, 0) << glued.err;
    EXPECT_EQ(glued.out, separate.out);
    EXPECT_NE(glued.out.find("3.0"), std::string::npos);
}

TEST(FacetcCli, ProfileSetsTheSpirvVersionAndWarnsWhereItDoesNotApply) {
    fs::path dir = scratch();
    const std::string source = (kCli / "compute.slang").string();
    CliRun v15 = facetc({source, "-profile", "spirv_1_5", "-target", "spirv", "-o", "k.spv"}, dir);
    ASSERT_EQ(v15.exitCode, 0) << v15.err;
    EXPECT_EQ(spirvWords(dir / "k.spv")[1], 0x00010500u);
    CliRun v10 = facetc({source, "-target", "spirv", "-o", "k0.spv"}, dir);
    EXPECT_EQ(spirvWords(dir / "k0.spv")[1], 0x00010000u);
    CliRun sm = facetc({source, "-profile", "sm_6_0", "-target", "glsl"}, dir);
    EXPECT_EQ(sm.exitCode, 0) << sm.err;
    EXPECT_NE(sm.err.find("facetc: warning: -profile sm_6_0: a Direct3D shader model does not apply"),
              std::string::npos)
        << sm.err;
    expectUsageError(facetc({source, "-profile", "spirv_9_9"}, dir), "unknown profile 'spirv_9_9'");
}

TEST(FacetcCli, MatrixLayoutOptions) {
    fs::path dir = scratch();
    const std::string source = (kCli / "compute.slang").string();
    EXPECT_EQ(facetc({source, "-matrix-layout-column-major", "-target", "glsl"}, dir).exitCode, 0);
    expectUsageError(facetc({source, "-matrix-layout-row-major", "-matrix-layout-column-major"}, dir), "conflict");
}

TEST(FacetcCli, WarningsAsErrorsAndDisabled) {
    fs::path dir = scratch();
    const std::string source = (kCli / "compute.slang").string();
    CliRun plain = facetc({source}, dir);
    EXPECT_EQ(plain.exitCode, 0);
    EXPECT_NE(plain.err.find("warning E0128"), std::string::npos) << plain.err;
    CliRun all = facetc({source, "-warnings-as-errors", "all"}, dir);
    EXPECT_EQ(all.exitCode, 1);
    EXPECT_NE(all.err.find("error E0128"), std::string::npos) << all.err;
    CliRun listed = facetc({source, "-warnings-as-errors", "E0128"}, dir);
    EXPECT_EQ(listed.exitCode, 1);
    CliRun other = facetc({source, "-warnings-as-errors", "319"}, dir);
    EXPECT_EQ(other.exitCode, 0);
    CliRun disabled = facetc({source, "-warnings-disable", "128"}, dir);
    EXPECT_EQ(disabled.exitCode, 0);
    EXPECT_EQ(disabled.err, "");
    CliRun wno = facetc({source, "-Wno-128", "-warnings-as-errors", "all"}, dir);
    EXPECT_EQ(wno.exitCode, 0) << wno.err;
}

TEST(FacetcCli, OptimizationLevelsRunTheSpirvOptimizer) {
    fs::path dir = scratch();
    const std::string source = (kCli / "compute.slang").string();
    for (const char* level : {"-O0", "-O1", "-O2", "-O3"}) {
        CliRun run = facetc({source, level, "-target", "spirv", "-o", std::string(level) + ".spv"}, dir);
        ASSERT_EQ(run.exitCode, 0) << level << ": " << run.err;
        EXPECT_TRUE(facet::glsl::validateSpirv(spirvWords(dir / (std::string(level) + ".spv"))).ok()) << level;
    }
    EXPECT_NE(readText(dir / "-O0.spv"), readText(dir / "-O2.spv"));
    EXPECT_LT(fs::file_size(dir / "-O3.spv"), fs::file_size(dir / "-O0.spv"));
    expectUsageError(facetc({source, "-O9"}, dir), "unknown optimization level '-O9'");
}

TEST(FacetcCli, DebugInfoWritesLineDirectivesAndOpLine) {
    fs::path dir = scratch();
    const std::string source = (kCli / "compute.slang").string();
    CliRun glsl = facetc({source, "-g", "-target", "glsl-gl"}, dir);
    ASSERT_EQ(glsl.exitCode, 0) << glsl.err;
    EXPECT_NE(glsl.out.find("#line 7 1\n"), std::string::npos) << glsl.out;  // outputBuffer[...] = ... on line 7
    EXPECT_NE(glsl.out.find("// #line file 1: " + source), std::string::npos) << glsl.out;
    CliRun asmText = facetc({source, "-g", "-target", "spirv-asm"}, dir);
    ASSERT_EQ(asmText.exitCode, 0) << asmText.err;
    EXPECT_NE(asmText.out.find("OpString \"" + source + "\""), std::string::npos) << asmText.out;
    EXPECT_NE(asmText.out.find("OpLine"), std::string::npos);
    CliRun none = facetc({source, "-g", "-line-directive-mode", "none", "-target", "glsl-gl"}, dir);
    EXPECT_EQ(none.out.find("#line"), std::string::npos) << none.out;
    CliRun plain = facetc({source, "-target", "glsl-gl"}, dir);
    EXPECT_EQ(plain.out.find("#line"), std::string::npos);
}

TEST(FacetcCli, DepfileListsEveryFileRead) {
    fs::path dir = scratch();
    const std::string source = (kCli / "uses-include.slang").string();
    CliRun run = facetc({source, "-I", (kCli / "include").string(), "-target", "spirv", "-o", "out.spv", "-depfile",
                      "out.d"}, dir);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    std::string rule = readText(dir / "out.d");
    EXPECT_EQ(rule.rfind("out.spv:", 0), 0u) << rule;
    EXPECT_NE(rule.find(source), std::string::npos) << rule;
    EXPECT_NE(rule.find("scale.slangh"), std::string::npos) << rule;
    CliRun noOutput = facetc({source, "-I", (kCli / "include").string(), "-depfile", "x.d"}, dir);
    EXPECT_EQ(noOutput.exitCode, 1);
    EXPECT_EQ(noOutput.err, "facetc: error: -depfile needs an output to name as the rule's target (-o or "
                            "-reflection-json)\n");
}

TEST(FacetcCli, EmitAliases) {
    fs::path dir = scratch();
    const std::string source = (kCli / "compute.slang").string();
    EXPECT_EQ(facetc({source, "-E"}, dir).out, facetc({source, "--emit=preprocessed"}, dir).out);
    CliRun ir = facetc({source, "-dump-ir"}, dir);
    EXPECT_EQ(ir.exitCode, 0) << ir.err;
    EXPECT_EQ(ir.out, facetc({source, "--emit=ir"}, dir).out);
    EXPECT_NE(ir.out.find("computeMain"), std::string::npos);
    CliRun kernel = facetc({source, "-dump-ir", "-entry", "computeMain"}, dir);
    EXPECT_EQ(kernel.out.rfind("// kernel computeMain\n", 0), 0u) << kernel.out;
}

TEST(FacetcCli, NoCodegenWritesReflectionButNoCode) {
    fs::path dir = scratch();
    CliRun run = facetc({(kCli / "compute.slang").string(), "-no-codegen", "-target", "spirv", "-o", "k.spv",
                      "-reflection-json", "k.json"}, dir);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_FALSE(fs::exists(dir / "k.spv"));
    EXPECT_NE(readText(dir / "k.json").find("outputBuffer"), std::string::npos);
}

TEST(FacetcCli, SeveralInputsMakeOneProgram) {
    fs::path dir = scratch();
    CliRun run = facetc({"-DSCALE=1.0", "-target", "glsl", "--", (kCli / "compute.slang").string(), shaders()}, dir);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    for (const char* entry : {"// entry computeMain\n", "// entry vsMain\n", "// entry fsMain\n"})
        EXPECT_NE(run.out.find(entry), std::string::npos) << entry;
}

TEST(FacetcCli, BadCommandLinesAreOneLineErrors) {
    fs::path dir = scratch();
    CliRun unknown = facetc({shaders(), "-frobnicate"}, dir);
    expectUsageError(unknown, "unknown option '-frobnicate'; the options are: -I, -D, -target");
    expectUsageError(facetc({shaders(), "-target"}, dir), "option -target needs a value");
    expectUsageError(facetc({shaders(), "-target", "dxil"}, dir), "unknown target 'dxil'");
    expectUsageError(facetc({shaders(), "-target", "glsl", "-target", "spirv"}, dir), "-target given twice");
    expectUsageError(facetc({shaders(), "-E", "-dump-ir"}, dir), "two different --emit kinds");
    expectUsageError(facetc({}, dir), "no input file");
    CliRun noOutput = facetc({shaders(), "-DSCALE=1.0", "-target", "spirv", "-entry", "fsMain"}, dir);
    EXPECT_EQ(noOutput.exitCode, 1);
    EXPECT_NE(noOutput.err.find("facetc: error: -target spirv writes binary SPIR-V: give -o FILE"), std::string::npos)
        << noOutput.err;
    CliRun missingFile = facetc({"/nonexistent/x.slang", "-target", "glsl"}, dir);
    EXPECT_EQ(missingFile.exitCode, 1);
    EXPECT_EQ(missingFile.err, "/nonexistent/x.slang: error E0001: cannot open '/nonexistent/x.slang'\n");
    CliRun noEntry = facetc({(kCli / "uses-include.slang").string(), "-I", (kCli / "include").string(), "-target",
                          "glsl", "-entry", "nothing"}, dir);
    EXPECT_EQ(noEntry.exitCode, 1);
    EXPECT_NE(noEntry.err.find("error E0003"), std::string::npos) << noEntry.err;
    EXPECT_EQ(noEntry.err.find("<unknown>"), std::string::npos) << noEntry.err;
}

TEST(FacetcCli, HelpAndVersion) {
    fs::path dir = scratch();
    CliRun help = facetc({"--help"}, dir);
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_EQ(help.out.rfind("usage: facetc", 0), 0u);
    EXPECT_NE(help.out.find("-matrix-layout-row-major"), std::string::npos);
    EXPECT_EQ(facetc({"-v"}, dir).exitCode, 0);
}

}  // namespace
