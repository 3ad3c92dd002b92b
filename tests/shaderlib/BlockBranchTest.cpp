// No branch in the blocks design's shaders depends on block data alone (docs/shaderlib.md, "Branches on block
// data"): lavapipe recompiles a shader at every descriptor-set bind when such a branch would remove most of it.
// First the analysis itself, on small shaders it must and must not flag; then every blocks-design fragment
// variant of the library, quad lights included.
#include <gtest/gtest.h>

#include "BlockBranchAnalysis.h"
#include "ShaderlibTestUtil.h"

namespace facet::shaderlib::testing {
namespace {

// A block, a varying, and branches whose arms are too large to become selects (one holds a loop).
constexpr const char* kProbeSource = R"(
struct Params { float threshold; int mode; float4 a; float4 b; };
ParameterBlock<Params> gParams;

float4 heavy(float2 uv, float4 seed) {
    float4 acc = seed;
    for (int i = 0; i < int(uv.y * 8.0); i++) {
        acc = sin(acc * 1.7 + uv.x);
        acc = cos(acc.yzwx * 0.3 - uv.y);
        acc = acc * acc + seed * exp(acc.w);
        acc = normalize(acc + float4(uv, uv.yx));
    }
    return acc;
}

bool enabled(float threshold) { float t = threshold * 2.0; return t > 1.0; }

[shader("vertex")]
float4 probeVertex(float4 position : POSITION, inout float2 uv : TEXCOORD0) : SV_Position { return position; }

[shader("fragment")]
float4 onBlockValue(float2 uv : TEXCOORD0) : SV_Target {
    if (gParams.threshold > 0.5) return heavy(uv, gParams.a);
    return gParams.b;
}

[shader("fragment")]
float4 onBlockValueThroughCalls(float2 uv : TEXCOORD0) : SV_Target {
    float threshold = gParams.threshold;
    float4 a = gParams.a;
    if (enabled(threshold)) return heavy(uv, a);
    return gParams.b;
}

[shader("fragment")]
float4 onBlockSwitch(float2 uv : TEXCOORD0) : SV_Target {
    switch (gParams.mode) {
        case 0: return heavy(uv, gParams.a);
        case 1: return heavy(uv.yx, gParams.b);
        default: return gParams.b;
    }
}

[shader("fragment")]
float4 onVarying(float2 uv : TEXCOORD0) : SV_Target {
    if (uv.x > 0.5) return heavy(uv, gParams.a);
    return gParams.b;
}

[shader("fragment")]
float4 onBlockValueAndVarying(float2 uv : TEXCOORD0) : SV_Target {
    if (uv.x > gParams.threshold) return heavy(uv, gParams.a);
    return gParams.b;
}
)";

/// The branches on block data of `fragment` (with the probe's vertex entry) in `module`, or the failure.
Result<std::vector<BlockDataBranch>> branchesOf(fc::Session& session, const fc::Module& module,
                                                const std::string& vertex, const std::string& fragment,
                                                const std::vector<std::string>& typeArgs) {
    auto program = compileAndCheck(session, module, vertex, fragment, typeArgs, fc::Target::Spirv);
    if (!program.ok()) return program.error();
    const fc::Kernel* kernel = kernelOf(*program.value(), fc::Stage::Fragment);
    if (!kernel) return makeError(fragment + ": no fragment kernel");
    return findBranchesOnBlockData(kernel->spirv);
}

std::string describeAll(const std::vector<BlockDataBranch>& branches) {
    std::string text;
    for (const BlockDataBranch& b : branches) text += "\n  " + describe(b);
    return text;
}

class BlockBranchProbe : public ::testing::Test {
protected:
    void SetUp() override {
        auto loaded = session.loadModuleFromSource("probe.slang", kProbeSource);
        ASSERT_TRUE(loaded.ok()) << loaded.message();
        module = loaded.value();
    }
    std::vector<BlockDataBranch> branches(const std::string& fragment) {
        auto found = branchesOf(session, *module, "probeVertex", fragment, {});
        EXPECT_TRUE(found.ok()) << found.message();
        return found.ok() ? found.value() : std::vector<BlockDataBranch>{};
    }

    fc::Session session{fc::SessionDesc{}};
    const fc::Module* module = nullptr;
};

TEST_F(BlockBranchProbe, FlagsABranchOnABlockValue) {
    auto found = branches("onBlockValue");
    ASSERT_EQ(found.size(), 1u) << describeAll(found);
    EXPECT_EQ(found[0].instruction, "OpBranchConditional");
    ASSERT_EQ(found[0].blocks.size(), 1u);
    EXPECT_NE(found[0].blocks[0].find("gParams"), std::string::npos) << describe(found[0]);
}

TEST_F(BlockBranchProbe, FlagsABranchOnABlockValueCopiedAndPassedToAFunction) {
    EXPECT_EQ(branches("onBlockValueThroughCalls").size(), 1u);
}

TEST_F(BlockBranchProbe, FlagsASwitchOnABlockValue) {
    auto found = branches("onBlockSwitch");
    ASSERT_EQ(found.size(), 1u) << describeAll(found);
    EXPECT_EQ(found[0].instruction, "OpSwitch");
}

TEST_F(BlockBranchProbe, IgnoresBranchesThatDependOnAVarying) {
    EXPECT_TRUE(branches("onVarying").empty()) << describeAll(branches("onVarying"));
    EXPECT_TRUE(branches("onBlockValueAndVarying").empty()) << describeAll(branches("onBlockValueAndVarying"));
}

TEST(BlockBranchAnalysis, RejectsAModuleSpirvToolsCannotRead) {
    EXPECT_FALSE(findBranchesOnBlockData({0x07230203u, 0x00010000u, 0u, 1u}).ok());
}

// Every material kind under light environments of every kind, quad lights (loaded beside forward) included.
TEST(BlockBranchLibrary, NoBlocksDesignFragmentBranchesOnBlockDataAlone) {
    fc::Session session(librarySessionDesc());
    auto forward = session.loadModuleFromFile(forwardDesignPath());
    ASSERT_TRUE(forward.ok()) << forward.message();
    auto scope = session.loadModuleFromSource("quad_scope.slang", "import forward;\nimport quad_light;\n");
    ASSERT_TRUE(scope.ok()) << scope.message();
    const char* const materials[] = {"LambertianMaterial", "TexturedLambertian", "GlossyMaterial",
                                     "StandardMaterialT<0>", "StandardMaterial", "StandardMaterialT<33>"};
    const char* const lights[] = {
        "LightPair<LightArray<DirectionalLight, 2>, LightPair<LightArray<PointLight, 4>, "
        "LightPair<LightArray<SpotLight, 3>, AmbientLight>>>",
        "LightPair<DirectionalLight, LightPair<QuadLight, AmbientLight>>",
        "LightArray<QuadLight, 2>",
    };
    int checked = 0;
    for (const char* material : materials)
        for (const char* light : lights) {
            auto program =
                compileForwardVariant(session, *forward.value(), *scope.value(), material, light, fc::Target::Spirv);
            ASSERT_TRUE(program.ok()) << program.message();
            const fc::Kernel* kernel = kernelOf(*program.value(), fc::Stage::Fragment);
            ASSERT_NE(kernel, nullptr);
            auto found = findBranchesOnBlockData(kernel->spirv);
            ASSERT_TRUE(found.ok()) << found.message();
            EXPECT_TRUE(found.value().empty())
                << "forwardFragment<" << material << ", " << light << ">:" << describeAll(found.value());
            ++checked;
        }
    EXPECT_EQ(checked, int(std::size(materials) * std::size(lights)));
}

}  // namespace
}  // namespace facet::shaderlib::testing
