// Every module of the library loads and checks with no diagnostic at all: through the Session (no error) and
// through facetc (nothing on stderr, so no warning either). The files that must not know about quad lights
// do not mention them.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "ShaderlibTestUtil.h"

namespace facet::shaderlib::testing {
namespace {

const char* const kModules[] = {
    "brdf/bxdf.slang",
    "materials/material.slang",
    "materials/lambertian_material.slang",
    "materials/textured_lambertian.slang",
    "materials/glossy_material.slang",
    "materials/standard_material.slang",
    "lights/lights.slang",
    "lights/light_composites.slang",
    "scene/frame.slang",
    "scene/shading.slang",
    "scene/forward.slang",
    "designs/uber.slang",
    "designs/preprocessor.slang",
};

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

class EveryModule : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryModule, LoadsThroughTheSession) {
    fc::Session session(librarySessionDesc());
    auto module = session.loadModuleFromFile(shaderLibraryRoot() + "/" + GetParam());
    ASSERT_TRUE(module.ok()) << module.message();
}

TEST_P(EveryModule, ChecksWithoutAnyDiagnosticInFacetc) {
    std::string command = std::string(FACETC_PATH) + " " + shaderLibraryRoot() + "/" + GetParam();
    for (const std::string& dir : shaderLibrarySearchPaths()) command += " -I " + dir;
    const std::string log = ::testing::TempDir() + "/facetc-" + std::to_string(std::rand()) + ".log";
    const int rc = std::system((command + " > " + log + " 2>&1").c_str());
    const std::string output = readFile(log);
    std::remove(log.c_str());
    EXPECT_EQ(rc, 0) << output;
    EXPECT_EQ(output, "") << command;
}

INSTANTIATE_TEST_SUITE_P(Shaderlib, EveryModule, ::testing::ValuesIn(kModules),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                             std::string name = info.param;
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

// The quad light is added by one file; the generic designs and the library they build on never name it.
TEST(QuadLightIsolation, OnlyTheUberAndPreprocessorDesignsMentionQuadLights) {
    for (const char* file : kModules) {
        const std::string name = file;
        if (name == "designs/uber.slang" || name == "designs/preprocessor.slang") continue;
        std::string text = readFile(shaderLibraryRoot() + "/" + name);
        ASSERT_FALSE(text.empty()) << name;
        for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
        EXPECT_EQ(text.find("quad"), std::string::npos) << name << " mentions quad lights";
    }
}

TEST(Modules, ABrokenModuleIsReportedWithItsLocation) {
    // The harness really sees errors: a material that misses a requirement of IMaterial fails to load.
    fc::Session session(librarySessionDesc());
    auto module = session.loadModuleFromSource("broken.slang", R"(
import material;
struct Broken : IMaterial {
    typedef Lambertian Pattern;
    Lambertian evalPattern(SurfaceGeometry geom) { Lambertian b; b.albedo = float3(1, 1, 1); return b; }
};
)");
    ASSERT_FALSE(module.ok());
    EXPECT_NE(module.message().find("broken.slang"), std::string::npos) << module.message();
}

}  // namespace
}  // namespace facet::shaderlib::testing
