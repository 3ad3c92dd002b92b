// `facetc -target glsl-vk` and `-target glsl-gl` over tests/compiler/glsl/golden/*.slang: the output must equal
// NAME.vk.glsl / NAME.gl.glsl, and must compile: the Vulkan text through glslang to SPIR-V that spirv-val
// accepts, the GL text through glslang as OpenGL 4.5 core GLSL. The first line `//FACETC-ARGS: ...` names the
// entry points, each with its -stage (and -specialize). FACET_UPDATE_GOLDEN=1 rewrites the goldens.
#include <gtest/gtest.h>

#include "Golden.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "Facetc.h"
#include "facet/glslang/GlslToSpirv.h"

namespace facet::compiler::driver {
namespace {

const char* kGoldenDir = "tests/compiler/glsl/golden";


std::vector<std::string> goldenInputs() {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(FACET_SOURCE_DIR) / kGoldenDir))
        if (entry.path().extension() == ".slang") names.push_back(entry.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

/// The output of several entries split at the "// entry NAME" lines facetc writes between them.
std::vector<std::string> splitEntries(const std::string& output, size_t count) {
    if (count <= 1) return {output};
    std::vector<std::string> parts;
    size_t at = output.find("// entry ");
    while (at != std::string::npos) {
        size_t next = output.find("\n// entry ", at + 1);
        size_t begin = output.find('\n', at) + 1;
        parts.push_back(output.substr(begin, next == std::string::npos ? std::string::npos : next + 1 - begin));
        at = next == std::string::npos ? next : next + 1;
    }
    return parts;
}

glsl::Stage stageOf(const std::string& stage) {
    ShaderStage parsed = ShaderStage::Compute;  // a golden without a stage is a compute kernel
    parseShaderStage(stage, parsed);
    return parsed;
}

class GlslGolden : public ::testing::TestWithParam<std::string> {};

TEST_P(GlslGolden, MatchesGoldenAndCompiles) {
    std::filesystem::current_path(FACET_SOURCE_DIR);
    const std::filesystem::path input = std::filesystem::path(kGoldenDir) / (GetParam() + ".slang");
    const std::vector<std::string> extra = facet::test::facetcArgumentsOf(facet::test::readText(input));
    for (const char* flavour : {"vk", "gl"}) {
        SCOPED_TRACE(flavour);
        std::vector<std::string> args = extra;
        args.insert(args.begin(),
                    {input.generic_string(), "-target", std::string(flavour) == "vk" ? "glsl-vk" : "glsl-gl"});
        auto options = parseOptions(args);
        ASSERT_TRUE(options.ok()) << options.message();
        FacetcResult result = runFacetc(options.value());
        EXPECT_TRUE(result.succeeded()) << result.diagnostics;
        EXPECT_EQ(result.diagnostics, "");
        std::filesystem::path expected = input;
        expected.replace_extension(std::string(".") + flavour + ".glsl");
        facet::test::expectGolden(expected, result.output);
        const std::vector<EntryPointRequest>& entries = options.value().entryPoints;
        const std::vector<std::string> parts = splitEntries(result.output, entries.size());
        ASSERT_EQ(parts.size(), entries.size()) << result.output;
        for (size_t i = 0; i < entries.size(); ++i) {
            ASSERT_FALSE(entries[i].stage.empty()) << "give every -entry of " << input << " a -stage";
            glsl::CompileOptions compile;
            compile.debugName = GetParam() + "." + entries[i].name + "." + flavour;
            if (std::string(flavour) == "vk") {
                auto spirv = glsl::compileGlslToSpirv(stageOf(entries[i].stage), parts[i], compile);
                ASSERT_TRUE(spirv.ok()) << spirv.message() << "\n" << parts[i];
                Status valid = glsl::validateSpirv(spirv.value());
                EXPECT_TRUE(valid.ok()) << valid.message();
            } else {
                Status gl = glsl::checkOpenGlGlsl(stageOf(entries[i].stage), parts[i], compile);
                EXPECT_TRUE(gl.ok()) << gl.message() << "\n" << parts[i];
            }
        }
    }
}

/// "location -> type" of the `in` or `out` declarations of one stage's GLSL (interpolation qualifiers aside).
std::map<int, std::string> interfaceOf(const std::string& glsl, const std::string& direction) {
    std::map<int, std::string> out;
    std::istringstream lines(glsl);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("layout(location = ", 0) != 0) continue;
        const int location = std::stoi(line.substr(18));
        std::istringstream words(line.substr(line.find(')') + 1));
        std::vector<std::string> w;
        for (std::string word; words >> word;) w.push_back(word);
        if (w.size() < 3) continue;
        if (w[0] == "flat" || w[0] == "noperspective" || w[0] == "centroid" || w[0] == "sample") w.erase(w.begin());
        if (w[0] == direction) out[location] = w[1];
    }
    return out;
}

// A vertex shader's outputs and the fragment shader's inputs of the same golden take the same locations with the
// same types, so the stages link on both APIs.
TEST(GlslStages, VertexOutputsMatchFragmentInputs) {
    std::filesystem::current_path(FACET_SOURCE_DIR);
    size_t pairs = 0;
    for (const std::string& name : goldenInputs()) {
        const std::filesystem::path input = std::filesystem::path(kGoldenDir) / (name + ".slang");
        auto options = parseOptions([&] {
            std::vector<std::string> args = facet::test::facetcArgumentsOf(facet::test::readText(input));
            args.insert(args.begin(), input.generic_string());
            return args;
        }());
        ASSERT_TRUE(options.ok());
        const std::vector<EntryPointRequest>& entries = options.value().entryPoints;
        for (const char* flavour : {"vk", "gl"}) {
            std::filesystem::path golden = input;
            golden.replace_extension(std::string(".") + flavour + ".glsl");
            const std::vector<std::string> parts = splitEntries(facet::test::readText(golden), entries.size());
            for (size_t v = 0; v < entries.size() && parts.size() == entries.size(); ++v)
                for (size_t f = 0; f < entries.size(); ++f) {
                    if (entries[v].stage != "vertex" || entries[f].stage != "fragment") continue;
                    EXPECT_EQ(interfaceOf(parts[v], "out"), interfaceOf(parts[f], "in")) << golden;
                    if (std::string(flavour) == "gl") {  // and the GL program links: blocks agree across stages
                        Status linked = glsl::checkOpenGlProgram(
                            {{glsl::Stage::Vertex, parts[v]}, {glsl::Stage::Fragment, parts[f]}}, name);
                        EXPECT_TRUE(linked.ok()) << linked.message();
                    }
                    ++pairs;
                }
        }
    }
    EXPECT_GE(pairs, 2u);
}

INSTANTIATE_TEST_SUITE_P(Files, GlslGolden, ::testing::ValuesIn(goldenInputs()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string name = info.param;
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

}  // namespace
}  // namespace facet::compiler::driver
