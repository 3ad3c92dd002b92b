// The C++ mirrors (facet/shaderlib/Mirrors.h) match the compiler's layouts: every field's offset and every
// struct's size, as Session::parameterBlockLayout reports them.
#include <gtest/gtest.h>

#include <cstddef>

#include "ShaderlibTestUtil.h"
#include "facet/shaderlib/Mirrors.h"

namespace facet::shaderlib::testing {
namespace {

struct FieldCheck {
    const char* path;
    size_t offset;
};

class MirrorLayout : public ::testing::Test {
protected:
    void SetUp() override {
        auto forward = m_session.loadModuleFromFile(forwardDesignPath());
        ASSERT_TRUE(forward.ok()) << forward.message();
        m_forward = forward.value();
        auto uber = m_session.loadModuleFromFile(uberDesignPath());
        ASSERT_TRUE(uber.ok()) << uber.message();
        m_uber = uber.value();
    }

    /// The block layout of `type` has `size` bytes of uniform data and each field at its mirror's offset.
    void expectLayout(const fc::Module& module, const std::string& type, size_t size,
                      const std::vector<FieldCheck>& fields) {
        auto t = m_session.findType(module, type);
        ASSERT_TRUE(t.ok()) << t.message();
        auto block = m_session.parameterBlockLayout(t.value());
        ASSERT_TRUE(block.ok()) << block.message();
        EXPECT_EQ(block.value()->uniformSize, size) << type;
        for (const FieldCheck& f : fields) {
            const auto* field = block.value()->findField(f.path);
            ASSERT_NE(field, nullptr) << type << "." << f.path;
            EXPECT_EQ(field->offset, f.offset) << type << "." << f.path;
        }
    }

    fc::Session m_session{librarySessionDesc()};
    fc::Module* m_forward = nullptr;
    fc::Module* m_uber = nullptr;
};

#define FIELD(Struct, member) offsetof(Struct, member)

TEST_F(MirrorLayout, CameraAndDrawTransform) {
    expectLayout(*m_forward, "Camera", sizeof(Camera),
                 {{"viewProj", FIELD(Camera, viewProj)}, {"position", FIELD(Camera, position)},
                  {"exposure", FIELD(Camera, exposure)}});
    expectLayout(*m_forward, "DrawTransform", sizeof(DrawTransform),
                 {{"world", FIELD(DrawTransform, world)}, {"normalMatrix", FIELD(DrawTransform, normalMatrix)}});
}

TEST_F(MirrorLayout, PunctualAndAmbientLights) {
    expectLayout(*m_forward, "DirectionalLight", sizeof(DirectionalLight),
                 {{"direction", FIELD(DirectionalLight, direction)},
                  {"intensity", FIELD(DirectionalLight, intensity)},
                  {"color", FIELD(DirectionalLight, color)}});
    expectLayout(*m_forward, "PointLight", sizeof(PointLight),
                 {{"position", FIELD(PointLight, position)}, {"range", FIELD(PointLight, range)},
                  {"color", FIELD(PointLight, color)}, {"intensity", FIELD(PointLight, intensity)}});
    expectLayout(*m_forward, "SpotLight", sizeof(SpotLight),
                 {{"position", FIELD(SpotLight, position)}, {"range", FIELD(SpotLight, range)},
                  {"direction", FIELD(SpotLight, direction)}, {"intensity", FIELD(SpotLight, intensity)},
                  {"color", FIELD(SpotLight, color)}, {"innerConeCos", FIELD(SpotLight, innerConeCos)},
                  {"outerConeCos", FIELD(SpotLight, outerConeCos)}});
    expectLayout(*m_forward, "AmbientLight", sizeof(AmbientLight), {{"color", FIELD(AmbientLight, color)}});
}

TEST_F(MirrorLayout, LightArrayOfFourPointLights) {
    using Array = LightArray<PointLight, 4>;
    expectLayout(*m_forward, "LightArray<PointLight, 4>", sizeof(Array),
                 {{"count", FIELD(Array, count)},
                  {"lights", FIELD(Array, lights)},
                  {"lights[3]", FIELD(Array, lights) + 3 * sizeof(PointLight)},
                  {"lights[3].intensity", FIELD(Array, lights) + 3 * sizeof(PointLight) + FIELD(PointLight, intensity)}});
}

TEST_F(MirrorLayout, Materials) {
    expectLayout(*m_forward, "LambertianMaterial", sizeof(LambertianMaterial),
                 {{"albedo", FIELD(LambertianMaterial, albedo)}});
    expectLayout(*m_forward, "TexturedLambertian", sizeof(TexturedLambertian),
                 {{"tint", FIELD(TexturedLambertian, tint)}});
    expectLayout(*m_forward, "GlossyMaterial", sizeof(GlossyMaterial),
                 {{"f0", FIELD(GlossyMaterial, f0)}, {"roughness", FIELD(GlossyMaterial, roughness)},
                  {"diffuse", FIELD(GlossyMaterial, diffuse)}});
    for (const char* type : {"StandardMaterialT<0>", "StandardMaterial"})
        expectLayout(*m_forward, type, sizeof(StandardMaterial),
                     {{"baseColorFactor", FIELD(StandardMaterial, baseColorFactor)},
                      {"metallicFactor", FIELD(StandardMaterial, metallicFactor)},
                      {"roughnessFactor", FIELD(StandardMaterial, roughnessFactor)},
                      {"emissiveFactor", FIELD(StandardMaterial, emissiveFactor)},
                      {"normalScale", FIELD(StandardMaterial, normalScale)},
                      {"occlusionStrength", FIELD(StandardMaterial, occlusionStrength)},
                      {"alphaCutoff", FIELD(StandardMaterial, alphaCutoff)},
                      {"uvTransform0", FIELD(StandardMaterial, uvTransform0)},
                      {"uvTransform1", FIELD(StandardMaterial, uvTransform1)}});
}

TEST_F(MirrorLayout, UberParams) {
    const size_t material = FIELD(UberParams, material);
    const size_t light5 = FIELD(UberParams, lights) + 5 * sizeof(UberLight);
    expectLayout(*m_uber, "UberParams", sizeof(UberParams),
                 {{"camera.exposure", FIELD(UberParams, camera) + FIELD(Camera, exposure)},
                  {"transform.normalMatrix", FIELD(UberParams, transform) + FIELD(DrawTransform, normalMatrix)},
                  {"material.layerCount", material + FIELD(UberMaterial, layerCount)},
                  {"material.flags", material + FIELD(UberMaterial, flags)},
                  {"material.normalScale", material + FIELD(UberMaterial, normalScale)},
                  {"material.occlusionStrength", material + FIELD(UberMaterial, occlusionStrength)},
                  {"material.emissiveFactor", material + FIELD(UberMaterial, emissiveFactor)},
                  {"material.baseAlpha", material + FIELD(UberMaterial, baseAlpha)},
                  {"material.alphaCutoff", material + FIELD(UberMaterial, alphaCutoff)},
                  {"material.uvTransform1", material + FIELD(UberMaterial, uvTransform1)},
                  {"material.layers[2].color", material + FIELD(UberMaterial, layers) + 2 * sizeof(UberLayer)},
                  {"material.layers[2].tag", material + FIELD(UberMaterial, layers) + 2 * sizeof(UberLayer) +
                                                 FIELD(UberLayer, tag)},
                  {"material.layers[2].roughness", material + FIELD(UberMaterial, layers) + 2 * sizeof(UberLayer) +
                                                       FIELD(UberLayer, roughness)},
                  {"material.layers[2].metallic", material + FIELD(UberMaterial, layers) + 2 * sizeof(UberLayer) +
                                                      FIELD(UberLayer, metallic)},
                  {"lightCount", FIELD(UberParams, lightCount)},
                  {"lights[5].position", light5 + FIELD(UberLight, position)},
                  {"lights[5].tag", light5 + FIELD(UberLight, tag)},
                  {"lights[5].direction", light5 + FIELD(UberLight, direction)},
                  {"lights[5].intensity", light5 + FIELD(UberLight, intensity)},
                  {"lights[5].color", light5 + FIELD(UberLight, color)},
                  {"lights[5].range", light5 + FIELD(UberLight, range)},
                  {"lights[5].innerConeCos", light5 + FIELD(UberLight, innerConeCos)},
                  {"lights[5].outerConeCos", light5 + FIELD(UberLight, outerConeCos)},
                  {"lights[5].corners[2]", light5 + FIELD(UberLight, corners) + 2 * 16}});
}

}  // namespace
}  // namespace facet::shaderlib::testing
