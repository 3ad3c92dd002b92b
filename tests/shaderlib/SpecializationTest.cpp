// Specialization really removes terms: StandardMaterialT's feature tests fold when kFeatures is known, so a
// variant's GLSL samples exactly the textures of its bits, and the uber design (run-time flags) samples all.
#include <gtest/gtest.h>

#include "ShaderlibTestUtil.h"

namespace facet::shaderlib::testing {
namespace {

const char* const kTextures[] = {"baseColorTexture", "metallicRoughnessTexture", "normalTexture",
                                 "occlusionTexture", "emissiveTexture"};
const uint32_t kBits[] = {kBaseColorTexture, kMetallicRoughnessTexture, kNormalTexture, kOcclusionTexture,
                          kEmissive};

std::string fragmentCode(fc::Session& session, const fc::Module& module, const std::string& material,
                         fc::Target target) {
    auto program = compileAndCheck(session, module, "forwardVertex", "forwardFragment", {material, "PointLight"},
                                   target);
    EXPECT_TRUE(program.ok()) << program.message();
    if (!program.ok()) return "";
    const fc::Kernel* fs = kernelOf(*program.value(), fc::Stage::Fragment);
    return fs ? fs->code : "";
}

TEST(Specialization, EachFeatureBitAddsExactlyItsTextureSample) {
    fc::Session session(librarySessionDesc());
    auto module = session.loadModuleFromFile(forwardDesignPath());
    ASSERT_TRUE(module.ok()) << module.message();
    for (fc::Target target : {fc::Target::GlslOpenGL, fc::Target::GlslVulkan}) {
        for (uint32_t features : {0u, 1u, 4u, 6u, 24u, 31u}) {
            const std::string code = fragmentCode(session, *module.value(), standardMaterialType(features), target);
            ASSERT_FALSE(code.empty());
            for (size_t t = 0; t < std::size(kTextures); ++t) {
                const bool expected = (features & kBits[t]) != 0;
                const auto calls = textureCallsMentioning(code, kTextures[t]);
                EXPECT_EQ(!calls.empty(), expected)
                    << fc::targetName(target) << " StandardMaterialT<" << features << ">: " << kTextures[t] << "\n"
                    << code;
            }
        }
    }
}

TEST(Specialization, FeatureZeroHasNoBranchOnFeatureBits) {
    // The folded tests leave no `& 4` behind: the variant is straight-line code.
    fc::Session session(librarySessionDesc());
    auto module = session.loadModuleFromFile(forwardDesignPath());
    ASSERT_TRUE(module.ok()) << module.message();
    const std::string code = fragmentCode(session, *module.value(), "StandardMaterialT<0>", fc::Target::GlslOpenGL);
    EXPECT_EQ(code.find("& 4"), std::string::npos) << code;
    EXPECT_EQ(code.find("& 16"), std::string::npos) << code;
}

TEST(Specialization, TheUberDesignSamplesEveryTextureBehindRunTimeFlags) {
    fc::Session session(librarySessionDesc());
    auto module = session.loadModuleFromFile(uberDesignPath());
    ASSERT_TRUE(module.ok()) << module.message();
    auto program = compileAndCheck(session, *module.value(), "uberVertex", "uberFragment", {}, fc::Target::GlslOpenGL);
    ASSERT_TRUE(program.ok()) << program.message();
    const fc::Kernel* fs = kernelOf(*program.value(), fc::Stage::Fragment);
    ASSERT_NE(fs, nullptr);
    for (const char* texture : kTextures)
        EXPECT_FALSE(textureCallsMentioning(fs->code, texture).empty()) << texture << "\n" << fs->code;
}

}  // namespace
}  // namespace facet::shaderlib::testing
