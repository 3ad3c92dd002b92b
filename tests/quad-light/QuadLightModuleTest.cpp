// "Adding the file changes no other file": quad lights come into the library through
// shaderlib/lights/quad_light.slang alone, with the LTC table it imports (quad_light_ltc_table.slang, written by
// facet-fit-ltc). No other library file names them (but the comparison designs and the C++ glue, which only
// spell type names); the generic forward pass, which does not import quad_light,
// specializes with a QuadLight environment to valid SPIR-V and to GLSL that glslang links for OpenGL; and a
// variant without quad lights compiles to the same bytes whether quad_light is loaded or not.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "QuadLibrary.h"
#include "facet/glslang/GlslToSpirv.h"

namespace facet::test {
namespace {

namespace fs = std::filesystem;
namespace fc = compiler;

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

/// Library files allowed to name quad lights: the light itself and its generated LTC table, the two comparison
/// designs (having to be edited for every new light is their weakness), the C++ glue (it composes type-name
/// strings) and the tools that generate the light's table.
bool exempt(const fs::path& relative) {
    std::string p = relative.generic_string();
    return p == "lights/quad_light.slang" || p == "lights/quad_light_ltc_table.slang" ||
           p == "designs/uber.slang" || p == "designs/preprocessor.slang" ||
           p.rfind("glue/", 0) == 0 || p.rfind("tools/", 0) == 0;
}

TEST(QuadLightByExtension, NoOtherLibraryFileNamesQuadLights) {
    const fs::path root = fs::path(FACET_SOURCE_DIR) / "shaderlib";
    ASSERT_TRUE(fs::exists(root / "lights/quad_light.slang"));
    std::string offenders;
    size_t scanned = 0;
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(root)) {
        if (!entry.is_regular_file()) continue;
        fs::path relative = fs::relative(entry.path(), root);
        if (exempt(relative)) continue;
        ++scanned;
        std::string text = readText(entry.path());
        for (const char* token : {"QuadLight", "IAcceptQuadLight", "quad_light"})
            if (text.find(token) != std::string::npos) offenders += relative.generic_string() + " names " + token + "\n";
    }
    EXPECT_GE(scanned, 5u) << "the library's modules were not found under " << root;
    EXPECT_EQ(offenders, "");
}

TEST(QuadLightByExtension, TheLightFileExtendsEveryBxdfItself) {
    std::string text = readText(fs::path(FACET_SOURCE_DIR) / "shaderlib/lights/quad_light.slang");
    for (const char* needle : {"module quad_light;", "import bxdf;", "import lights;", "extension IBxDF : IAcceptQuadLight",
                               "extension Lambertian : IAcceptQuadLight", "extension GgxSpecular : IAcceptQuadLight",
                               "extension MetallicRoughness : IAcceptQuadLight", "struct QuadLight : ILightEnv"})
        EXPECT_NE(text.find(needle), std::string::npos) << "quad_light.slang lacks '" << needle << "'";
    // It imports the two modules it builds on and its generated table, nothing else.
    std::istringstream lines(text);
    std::string line, imports;
    while (std::getline(lines, line))
        if (line.rfind("import ", 0) == 0 || line.rfind("__exported import ", 0) == 0) imports += line + "\n";
    EXPECT_EQ(imports, "import bxdf;\nimport lights;\nimport quad_light_ltc_table;\n");
}

TEST(QuadLightByExtension, ForwardPassDoesNotSeeQuadLights) {
    std::string forward = readText(fs::path(FACET_SOURCE_DIR) / "shaderlib/scene/forward.slang");
    ASSERT_FALSE(forward.empty());
    EXPECT_EQ(forward.find("quad_light"), std::string::npos);
    // Nor through its imports: a session with forward alone has no QuadLight type.
    fc::Session session(librarySessionDesc());
    auto module = session.loadModule("forward");
    ASSERT_TRUE(module.ok()) << module.message();
    EXPECT_FALSE(session.findType(*module.value(), "QuadLight").ok());
}

TEST(QuadLightByExtension, ForwardFragmentSpecializesWithAQuadLight) {
    fc::Session session(librarySessionDesc());
    for (fc::Target target : {fc::Target::Spirv, fc::Target::GlslOpenGL}) {
        SCOPED_TRACE(target == fc::Target::Spirv ? "spirv" : "glsl-gl");
        auto program = compileForward(session, true, kQuadLights, target);
        ASSERT_TRUE(program.ok()) << program.message();
        ASSERT_EQ(program.value()->kernels.size(), 2u);
        const fc::Kernel& fragment = program.value()->kernels[1];
        // The quad path is in the kernel: the metallic-roughness BxDF's extension method and the LTC table.
        EXPECT_NE(fragment.code.find("acceptQuadLight"), std::string::npos);
        EXPECT_NE(fragment.code.find("kLtcInverse"), std::string::npos);
        if (target == fc::Target::Spirv) {
            for (const fc::Kernel& kernel : program.value()->kernels) {
                ASSERT_FALSE(kernel.spirv.empty());
                Status valid = glsl::validateSpirv(kernel.spirv);
                EXPECT_TRUE(valid.ok()) << valid.message();
            }
        } else {
            Status linked = glsl::checkOpenGlProgram({{glsl::Stage::Vertex, program.value()->kernels[0].code},
                                                      {glsl::Stage::Fragment, fragment.code}},
                                                     "forward with a quad light");
            EXPECT_TRUE(linked.ok()) << linked.message();
        }
    }
}

TEST(QuadLightByExtension, VariantsWithoutQuadLightsAreUnchangedByLoadingIt) {
    for (fc::Target target : {fc::Target::Spirv, fc::Target::GlslOpenGL}) {
        SCOPED_TRACE(target == fc::Target::Spirv ? "spirv" : "glsl-gl");
        fc::Session without(librarySessionDesc());
        fc::Session with(librarySessionDesc());
        auto plain = compileForward(without, false, kPlainLights, target);
        auto loaded = compileForward(with, true, kPlainLights, target);
        ASSERT_TRUE(plain.ok()) << plain.message();
        ASSERT_TRUE(loaded.ok()) << loaded.message();
        ASSERT_EQ(plain.value()->kernels.size(), loaded.value()->kernels.size());
        for (size_t k = 0; k < plain.value()->kernels.size(); ++k) {
            EXPECT_EQ(plain.value()->kernels[k].code, loaded.value()->kernels[k].code) << "kernel " << k;
            EXPECT_EQ(plain.value()->kernels[k].spirv, loaded.value()->kernels[k].spirv) << "kernel " << k;
            EXPECT_EQ(loaded.value()->kernels[k].code.find("Quad"), std::string::npos);
        }
        if (target == fc::Target::Spirv) {
            EXPECT_FALSE(plain.value()->kernels[1].spirv.empty());
        }
    }
}

TEST(QuadLightByExtension, EveryLibraryBxdfAcceptsQuadLights) {
    // The Lambertian and GlossyBxDF patterns (the standard material's is above) through the same light.
    fc::Session session(librarySessionDesc());
    for (const char* material : {"LambertianMaterial", "GlossyMaterial", "TexturedLambertian"}) {
        SCOPED_TRACE(material);
        auto program = compileForward(session, true, "QuadLight", fc::Target::Spirv, material);
        ASSERT_TRUE(program.ok()) << program.message();
        EXPECT_NE(program.value()->kernels[1].code.find("acceptQuadLight"), std::string::npos);
        Status valid = glsl::validateSpirv(program.value()->kernels[1].spirv);
        EXPECT_TRUE(valid.ok()) << valid.message();
    }
}

}  // namespace
}  // namespace facet::test
