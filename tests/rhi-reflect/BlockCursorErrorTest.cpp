// Block cursor errors: each names the whole path, what the field expects and what was given; navigation errors
// travel to the next write; a failed write changes nothing.
#include "CursorFixture.h"

namespace facet::test {
namespace {

using rhi::reflect::BlockCursor;

class BlockCursorErrors : public CursorFixture {
protected:
    /// The write's error message; fails the test when the write succeeded.
    static std::string errorOf(const Status& s) {
        EXPECT_FALSE(s.ok()) << "the write was accepted";
        return s.message();
    }
};

TEST_F(BlockCursorErrors, IndexOutOfRangeNamesThePath) {
    makeBlock("LightPair<LightArray<PointLight, 2>, DirectionalLight>");
    const float p[3] = {1, 2, 3};
    EXPECT_EQ(errorOf(cursor()["head"]["lights"][3]["position"].setFloats(p, 3)),
              "LightPair<LightArray<PointLight,2>,DirectionalLight>.head.lights[3]: index 3 out of range (array of 2)");
    EXPECT_FALSE(cursor()["head"]["lights"][3].valid());
    EXPECT_EQ(errorOf(cursor()["head"]["lights"][-1].set(1.0f)),
              "LightPair<LightArray<PointLight,2>,DirectionalLight>.head.lights[-1]: index -1 is negative");
}

TEST_F(BlockCursorErrors, UnknownFieldsListTheKnownOnes) {
    makeBlock("LightPair<LightArray<PointLight, 2>, DirectionalLight>");
    EXPECT_EQ(errorOf(cursor()["tail"]["colour"].setFloats(nullptr, 3)),
              "LightPair<LightArray<PointLight,2>,DirectionalLight>.tail: no field 'colour' in DirectionalLight "
              "(its fields: direction, intensity, color)");
    // The first error is the one reported, however far the chain goes on.
    std::string chained = errorOf(cursor()["nope"]["more"][5].set(1.0f));
    EXPECT_NE(chained.find("no field 'nope'"), std::string::npos) << chained;
    EXPECT_EQ(chained.find("more"), std::string::npos) << chained;
}

TEST_F(BlockCursorErrors, WrongStepKinds) {
    makeBlock("Everything");
    EXPECT_EQ(errorOf(cursor()["f"]["x"].set(1.0f)),
              "Everything.f: is a float (scalar), not a struct: it has no field 'x'");
    EXPECT_EQ(errorOf(cursor()["v3"][0].set(1.0f)), "Everything.v3: is a float3 (vector), not an array: it has no element 0");
    std::string unindexed = errorOf(cursor()["items"]["tex"].setTexture(texture("t")));
    EXPECT_NE(unindexed.find("Everything.items: is a Item[2] (array), not a struct: it has no field 'tex' (index the array first)"),
              std::string::npos)
        << unindexed;
}

TEST_F(BlockCursorErrors, WrongScalarKinds) {
    makeBlock("Everything");
    EXPECT_EQ(errorOf(cursor()["items"][0]["tag"].set(1.0f)), "Everything.items[0].tag: expected int, given float");
    EXPECT_EQ(errorOf(cursor()["u"].set(1)), "Everything.u: expected uint, given int");
    EXPECT_EQ(errorOf(cursor()["f"].set(1u)), "Everything.f: expected float, given uint");
    EXPECT_EQ(errorOf(cursor()["flag"].set(1)), "Everything.flag: expected bool, given int");
    EXPECT_EQ(errorOf(cursor()["ivec"].set(1.0f)), "Everything.ivec: expected int4 (4 ints), given float");
    const float f4[4] = {1, 2, 3, 4};
    EXPECT_EQ(errorOf(cursor()["ivec"].setFloats(f4, 4)), "Everything.ivec: expected int4 (4 ints), given 4 floats");
}

TEST_F(BlockCursorErrors, WrongCounts) {
    makeBlock("Everything");
    const float v[16] = {};
    EXPECT_EQ(errorOf(cursor()["items"][1]["color"].setFloats(v, 3)),
              "Everything.items[1].color: expected float4 (4 floats), given 3 floats");
    EXPECT_EQ(errorOf(cursor()["m3"].setFloats(v, 16)), "Everything.m3: expected float3x3 (9 floats), given 16 floats");
    EXPECT_EQ(errorOf(cursor()["weights"].setFloats(v, 4)),
              "Everything.weights: expected float[3] (3 floats), given 4 floats");
    EXPECT_EQ(errorOf(cursor()["v3"].set(1.0f)), "Everything.v3: expected float3 (3 floats), given float");
    EXPECT_EQ(errorOf(cursor()["lights"]["tail"].setBytes(v, 16)),
              "Everything.lights.tail: expected DirectionalLight (32 bytes), given 16 bytes");
}

TEST_F(BlockCursorErrors, PlainDataAndResourcesDoNotMix) {
    makeBlock("Everything");
    auto t = texture("t");
    EXPECT_EQ(errorOf(cursor()["f"].setTexture(t)), "Everything.f: expected float, given a texture");
    std::string toStruct = errorOf(cursor()["lights"]["tail"].set(1.0f));
    EXPECT_EQ(toStruct.rfind("Everything.lights.tail: expected DirectionalLight (a struct: write its fields, or "
                             "setBytes with its 32 bytes), given float",
                             0),
              0u)
        << toStruct;
    std::string toTexture = errorOf(cursor()["items"][0]["tex"].set(1.0f));
    EXPECT_NE(toTexture.find("Everything.items[0].tex: expected Texture2D"), std::string::npos) << toTexture;
    EXPECT_NE(toTexture.find("given float"), std::string::npos) << toTexture;
    auto sampler = m_device.createSampler({});
    ASSERT_TRUE(sampler.ok());
    std::string samplerToTexture = errorOf(cursor()["items"][0]["tex"].setSampler(sampler.value()));
    EXPECT_NE(samplerToTexture.find("(a texture), given a sampler"), std::string::npos) << samplerToTexture;
    EXPECT_NE(errorOf(cursor()["samp"].setTexture(t)).find("Everything.samp: expected SamplerState (a sampler), given a texture"),
              std::string::npos);
    std::string bytesOfResource = errorOf(cursor()["samp"].setBytes(&t, 4));
    EXPECT_NE(bytesOfResource.find("no plain data"), std::string::npos) << bytesOfResource;
}

TEST_F(BlockCursorErrors, FailedWritesChangeNothing) {
    makeBlock("Everything");
    const std::vector<uint8_t> before = m_block->uniformBytes();
    const float v[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
    EXPECT_FALSE(cursor()["m4"].setFloats(v, 15).ok());
    EXPECT_FALSE(cursor()["items"][2]["color"].setFloats(v, 4).ok());
    EXPECT_FALSE(cursor()["weights"].setBytes(v, 16).ok());
    EXPECT_EQ(m_block->uniformBytes(), before);
    EXPECT_EQ(m_block->binding(slotOf("items.tex"), 0).texture, nullptr);
}

TEST_F(BlockCursorErrors, UnboundCursor) {
    BlockCursor unbound;
    EXPECT_FALSE(unbound.valid());
    EXPECT_FALSE(unbound["x"][0].set(1.0f).ok());
    EXPECT_EQ(unbound.status().message(), "the cursor is not bound to a block");
}

TEST_F(BlockCursorErrors, PathDepthIsBounded) {
    auto module = m_session.loadModuleFromSource("deep.slang", R"(
struct L0 { float x; };
struct L1 { L0 a[2]; }; struct L2 { L1 a[2]; }; struct L3 { L2 a[2]; }; struct L4 { L3 a[2]; };
struct L5 { L4 a[2]; }; struct L6 { L5 a[2]; }; struct L7 { L6 a[2]; }; struct L8 { L7 a[2]; };
struct L9 { L8 a[2]; };
)");
    ASSERT_TRUE(module.ok()) << module.message();
    m_module = module.value();
    makeBlock("L9");
    BlockCursor c = cursor();
    for (int i = 0; i < 9; ++i) c = c["a"][0];  // 18 steps
    std::string message = errorOf(c["x"].set(1.0f));
    EXPECT_NE(message.find("longer than 16 steps"), std::string::npos) << message;
}

}  // namespace
}  // namespace facet::test
