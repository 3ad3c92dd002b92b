// A matrix of specializations of the three designs compiles for Vulkan (SPIR-V through spirv-val) and for
// OpenGL (both stages compiled and linked by glslang as a GL 4.5 driver would): the blocks design for every
// material kind under single lights, arrays and nests of every light kind; the uber design; and the
// preprocessor design with pasted preludes.
#include <gtest/gtest.h>

#include "ShaderlibTestUtil.h"

namespace facet::shaderlib::testing {
namespace {

const char* const kMaterials[] = {
    "LambertianMaterial",   "TexturedLambertian",   "GlossyMaterial",       "StandardMaterialT<0>",
    "StandardMaterialT<1>", "StandardMaterialT<6>", "StandardMaterialT<24>", "StandardMaterial",
    "StandardMaterialT<33>", "StandardMaterialT<64>",  // alpha mask with a base color texture; blend without
};

const char* const kLightEnvironments[] = {
    "DirectionalLight",
    "PointLight",
    "SpotLight",
    "AmbientLight",
    "NoLights",
    "LightArray<PointLight, 16>",
    "LightPair<DirectionalLight, LightArray<PointLight, 16>>",
    "LightPair<LightArray<DirectionalLight, 2>, LightPair<LightArray<PointLight, 4>, "
    "LightPair<LightArray<SpotLight, 3>, AmbientLight>>>",
};

const fc::Target kTargets[] = {fc::Target::Spirv, fc::Target::GlslOpenGL};

TEST(VariantMatrix, BlocksDesignForEveryMaterialAndLightEnvironment) {
    fc::Session session(librarySessionDesc());
    auto module = session.loadModuleFromFile(forwardDesignPath());
    ASSERT_TRUE(module.ok()) << module.message();
    int compiled = 0;
    for (const char* material : kMaterials)
        for (const char* lights : kLightEnvironments)
            for (fc::Target target : kTargets) {
                auto program = compileAndCheck(session, *module.value(), "forwardVertex", "forwardFragment",
                                               {material, lights}, target);
                EXPECT_TRUE(program.ok()) << program.message();
                if (!program.ok()) continue;
                ++compiled;
                // Blocks 0..3: camera, draw, material, lights.
                const auto& bindings = program.value()->bindings;
                const auto* camera = bindings.findBlock("gCamera");
                const auto* draw = bindings.findBlock("gDraw");
                const auto* mat = bindings.findBlock("material");
                const auto* env = bindings.findBlock("lights");
                ASSERT_TRUE(camera && draw && mat && env) << material << " " << lights;
                EXPECT_EQ(camera->vkSet, 0u);
                EXPECT_EQ(draw->vkSet, 1u);
                EXPECT_EQ(mat->vkSet, 2u);
                EXPECT_EQ(env->vkSet, 3u);
            }
    EXPECT_EQ(compiled, int(std::size(kMaterials) * std::size(kLightEnvironments) * std::size(kTargets)));
}

TEST(VariantMatrix, UberDesign) {
    fc::Session session(librarySessionDesc());
    auto module = session.loadModuleFromFile(uberDesignPath());
    ASSERT_TRUE(module.ok()) << module.message();
    for (fc::Target target : kTargets) {
        auto program = compileAndCheck(session, *module.value(), "uberVertex", "uberFragment", {}, target);
        ASSERT_TRUE(program.ok()) << program.message();
        const auto* params = program.value()->bindings.findBlock("gParams");
        ASSERT_NE(params, nullptr);
        EXPECT_NE(params->layout.findSlot("normalTexture"), nullptr);
        EXPECT_NE(params->layout.findField("lights[31].corners[3]"), nullptr);
    }
}

struct PreprocessorVariant {
    const char* material;
    const char* lights;
};

const PreprocessorVariant kPreprocessorVariants[] = {
    {"LambertianMaterial", "DirectionalLight"},
    {"TexturedLambertian", "LightArray<PointLight, 4>"},
    {"GlossyMaterial", "LightPair<SpotLight, AmbientLight>"},
    {"StandardMaterialT<0>", "PointLight"},
    {"StandardMaterial", "LightPair<DirectionalLight, LightPair<LightArray<PointLight, 16>, AmbientLight>>"},
    {"StandardMaterialT<5>", "NoLights"},
};

TEST(VariantMatrix, PreprocessorDesignWithPastedPreludes) {
    int index = 0;
    for (const PreprocessorVariant& v : kPreprocessorVariants)
        for (fc::Target target : kTargets) {
            // One session per variant, as a host that pastes text compiles each combination as a new module.
            fc::Session session(librarySessionDesc());
            auto source = preprocessorSource(v.material, v.lights, false);
            ASSERT_TRUE(source.ok()) << source.message();
            const std::string path = "preprocessor_" + std::to_string(index++) + ".slang";
            auto module = session.loadModuleFromSource(path, source.value());
            ASSERT_TRUE(module.ok()) << v.material << " " << v.lights << ": " << module.message();
            auto program = compileAndCheck(session, *module.value(), "preprocessorVertex", "preprocessorFragment",
                                           {}, target);
            EXPECT_TRUE(program.ok()) << v.material << " " << v.lights << ": " << program.message();
            if (!program.ok()) continue;
            // Every parameter is loose: the one block is $Globals, holding the four globals.
            const auto& blocks = program.value()->bindings.blocks;
            ASSERT_EQ(blocks.size(), 1u) << v.material << " " << v.lights;
            EXPECT_NE(blocks[0].layout.findField("gCamera.exposure"), nullptr);
            EXPECT_NE(blocks[0].layout.findField("gDraw.normalMatrix"), nullptr);
        }
}

TEST(VariantMatrix, BlocksDesignWithQuadLightsAddedByImportAlone) {
    // forward.slang knows nothing of quad lights: a host loads quad_light next to it and resolves the light
    // types in a module that imports both.
    fc::Session session(librarySessionDesc());
    auto forward = session.loadModuleFromFile(forwardDesignPath());
    ASSERT_TRUE(forward.ok()) << forward.message();
    auto scope = session.loadModuleFromSource("quad_scope.slang", "import forward;\nimport quad_light;\n");
    ASSERT_TRUE(scope.ok()) << scope.message();
    const char* const lights[] = {"QuadLight", "LightPair<DirectionalLight, LightArray<QuadLight, 2>>"};
    for (const char* material : {"LambertianMaterial", "GlossyMaterial", "StandardMaterial"})
        for (const char* light : lights)
            for (fc::Target target : kTargets) {
                auto program = compileForwardVariant(session, *forward.value(), *scope.value(), material, light, target);
                EXPECT_TRUE(program.ok()) << program.message();
            }
}

TEST(VariantMatrix, PreprocessorDesignWithQuadLights) {
    for (fc::Target target : kTargets) {
        fc::Session session(librarySessionDesc());
        const LightCounts counts{.directional = 1, .quad = 2, .ambient = true};
        auto source = preprocessorSource("StandardMaterialT<3>", lightEnvironmentType(counts),
                                         lightEnvironmentUsesQuadLights(counts));
        ASSERT_TRUE(source.ok()) << source.message();
        auto module = session.loadModuleFromSource("preprocessor_quad.slang", source.value());
        ASSERT_TRUE(module.ok()) << module.message();
        auto program = compileAndCheck(session, *module.value(), "preprocessorVertex", "preprocessorFragment", {},
                                       target);
        EXPECT_TRUE(program.ok()) << program.message();
    }
}

TEST(VariantMatrix, APreludeNamingAnUnknownTypeFails) {
    fc::Session session(librarySessionDesc());
    auto source = preprocessorSource("NoSuchMaterial", "DirectionalLight", false);
    ASSERT_TRUE(source.ok()) << source.message();
    auto module = session.loadModuleFromSource("preprocessor_bad.slang", source.value());
    EXPECT_FALSE(module.ok());
}

}  // namespace
}  // namespace facet::shaderlib::testing
