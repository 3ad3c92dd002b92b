// The glue's strings: search paths, material type names, light environment types (deterministic, only the
// kinds present) and the paths of each kind's lights, which must exist in the block the compiler lays out.
#include <gtest/gtest.h>

#include <filesystem>

#include "ShaderlibTestUtil.h"

namespace facet::shaderlib::testing {
namespace {

TEST(Glue, SearchPathsAreAbsoluteFoldersThatExist) {
    const auto paths = shaderLibrarySearchPaths();
    ASSERT_EQ(paths.size(), 5u);
    for (const std::string& p : paths) {
        EXPECT_TRUE(std::filesystem::path(p).is_absolute()) << p;
        EXPECT_TRUE(std::filesystem::is_directory(p)) << p;
    }
    EXPECT_TRUE(std::filesystem::exists(forwardDesignPath()));
    EXPECT_TRUE(std::filesystem::exists(uberDesignPath()));
    EXPECT_TRUE(std::filesystem::exists(preprocessorDesignPath()));
}

TEST(Glue, StandardMaterialTypeNames) {
    EXPECT_EQ(standardMaterialType(5), "StandardMaterialT<5>");
    EXPECT_EQ(standardMaterialType(0), "StandardMaterialT<0>");
    EXPECT_EQ(standardMaterialType(31 + 32), "StandardMaterialT<63>");
    EXPECT_EQ(standardMaterialType(31 + 128), "StandardMaterialT<159>");
    EXPECT_EQ(standardMaterialType(31 + 256), "StandardMaterialT<31>");
}

TEST(Glue, LightEnvironmentTypes) {
    EXPECT_EQ(lightEnvironmentType({}), "NoLights");
    EXPECT_EQ(lightEnvironmentType({.directional = 1}), "DirectionalLight");
    EXPECT_EQ(lightEnvironmentType({.point = 3}), "LightArray<PointLight, 3>");
    EXPECT_EQ(lightEnvironmentType({.directional = 1, .point = 4}),
              "LightPair<DirectionalLight, LightArray<PointLight, 4>>");
    EXPECT_EQ(lightEnvironmentType({.directional = 2, .point = 1, .spot = 3, .quad = 1, .ambient = true}),
              "LightPair<LightArray<DirectionalLight, 2>, LightPair<PointLight, LightPair<LightArray<SpotLight, 3>, "
              "LightPair<QuadLight, AmbientLight>>>>");
    EXPECT_FALSE(lightEnvironmentUsesQuadLights({.point = 2}));
    EXPECT_TRUE(lightEnvironmentUsesQuadLights({.quad = 2}));
}

TEST(Glue, LightEnvironmentPartsHaveTheirPaths) {
    const auto parts = lightEnvironmentParts({.directional = 1, .point = 4, .spot = 2, .ambient = true});
    ASSERT_EQ(parts.size(), 4u);
    EXPECT_EQ(parts[0].path, "head");
    EXPECT_EQ(parts[0].lightPath(0), "head");
    EXPECT_EQ(parts[1].path, "tail.head");
    EXPECT_EQ(parts[1].lightPath(3), "tail.head.lights[3]");
    EXPECT_EQ(parts[1].countPath(), "tail.head.count");
    EXPECT_EQ(parts[2].path, "tail.tail.head");
    EXPECT_EQ(parts[3].path, "tail.tail.tail");
    EXPECT_EQ(parts[3].kind, LightKind::Ambient);
    const auto single = lightEnvironmentParts({.point = 2});
    ASSERT_EQ(single.size(), 1u);
    EXPECT_EQ(single[0].lightPath(1), "lights[1]");
    EXPECT_EQ(single[0].countPath(), "count");
}

TEST(Glue, EveryPathOfAComposedEnvironmentIsAFieldOfItsBlock) {
    fc::Session session(librarySessionDesc());
    auto module = session.loadModuleFromFile(forwardDesignPath());
    ASSERT_TRUE(module.ok()) << module.message();
    const LightCounts cases[] = {{.directional = 1},
                                 {.point = 16},
                                 {.directional = 1, .point = 4, .spot = 2, .ambient = true},
                                 {.directional = 3, .spot = 1}};
    for (const LightCounts& counts : cases) {
        const std::string typeName = lightEnvironmentType(counts);
        auto type = session.findType(*module.value(), typeName);
        ASSERT_TRUE(type.ok()) << typeName << ": " << type.message();
        auto block = session.parameterBlockLayout(type.value());
        ASSERT_TRUE(block.ok()) << block.message();
        for (const LightEnvironmentPart& part : lightEnvironmentParts(counts)) {
            if (part.isArray) {
                EXPECT_NE(block.value()->findField(part.countPath()), nullptr) << part.countPath();
            }
            const char* field = part.kind == LightKind::Ambient ? "color" : "intensity";
            for (uint32_t i = 0; i < part.count; ++i) {
                const std::string path = part.lightPath(i);
                const std::string full = path.empty() ? field : path + "." + field;
                EXPECT_NE(block.value()->findField(full), nullptr) << typeName << ": " << full;
            }
        }
    }
}

TEST(Glue, PreprocessorPrelude) {
    EXPECT_EQ(preprocessorPrelude("LambertianMaterial", "PointLight", false),
              "#define MATERIAL_TYPE LambertianMaterial\n#define LIGHT_ENV_TYPE PointLight\n");
    EXPECT_NE(preprocessorPrelude("A", "B", true).find("#define USE_QUAD_LIGHTS 1\n"), std::string::npos);
    auto source = preprocessorSource("A", "B", false);
    ASSERT_TRUE(source.ok()) << source.message();
    EXPECT_EQ(source.value().rfind("#define MATERIAL_TYPE A\n", 0), 0u);
    EXPECT_NE(source.value().find("preprocessorFragment"), std::string::npos);
}

}  // namespace
}  // namespace facet::shaderlib::testing
