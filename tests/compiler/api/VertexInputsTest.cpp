// Kernel::vertexInputs (compiler/layout/VertexInputs.h) against the code: for a vertex entry with a struct
// parameter holding a nested struct and a matrix, a loose parameter, a system value and an output parameter,
// every reflected input sits at the location the emitted GLSL declares it at, on every target, and the
// generic arguments of a generic vertex entry decide the inputs' types.
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>

#include "facet/compiler/Session.h"

namespace facet::compiler::testing {
namespace {

constexpr const char* kVertex = R"(
interface IShape { float3 place(float3 p); };
struct Flat : IShape { float3 place(float3 p) { return float3(p.xy, 0.0); } };

struct Inner { float2 uv : TEXCOORD0; uint id : BLENDINDICES; };
struct VertexIn { float3 position : POSITION; Inner inner; float4x4 instance : INSTANCE; };
struct VertexOut {
    float4 position : SV_Position;
    float2 uv : TEXCOORD0;
    nointerpolation uint id : BLENDINDICES;
};

[shader("vertex")]
VertexOut plainVertex(VertexIn v, float weight : BLENDWEIGHT, uint vertexId : SV_VertexID,
                      out float4 extra : TEXCOORD1) {
    VertexOut o;
    o.position = mul(v.instance, float4(v.position * weight, 1.0));
    o.uv = v.inner.uv;
    o.id = v.inner.id + vertexId;
    extra = float4(weight, 0.0, 0.0, 1.0);
    return o;
}

[shader("vertex")]
float4 genericVertex<S : IShape>(float3 position : POSITION, int4 joints : JOINTS) : SV_Position {
    S shape;
    return float4(shape.place(position), float(joints.x));
}
)";

const Kernel& compileVertex(Session& session, const char* entryName, Target target,
                            std::vector<SpecializationArg> args = {}) {
    auto module = session.loadModuleFromSource("vertex.slang", kVertex);
    EXPECT_TRUE(module.ok()) << module.message();
    auto entry = session.findEntryPoint(*module.value(), entryName);
    EXPECT_TRUE(entry.ok()) << entry.message();
    ProgramRequest request;
    request.entryPoints = {entry.value()};
    request.args = std::move(args);
    request.target = target;
    auto program = session.compileProgram(request);
    EXPECT_TRUE(program.ok()) << program.message();
    static Kernel failed;
    return program.ok() ? program.value()->kernels[0] : failed;
}

/// The location the GLSL gives the input global `in_<name>` (dots of nested fields as underscores), or -1.
int declaredLocation(const std::string& code, std::string name) {
    std::replace(name.begin(), name.end(), '.', '_');
    std::smatch match;
    const std::regex declaration("layout\\(location = (\\d+)\\) (flat )?in \\w+ in_" + name + ";");
    return std::regex_search(code, match, declaration) ? std::stoi(match[1]) : -1;
}

TEST(VertexInputs, LocationsAreTheEmittedOnes) {
    for (Target target : {Target::Spirv, Target::GlslVulkan, Target::GlslOpenGL}) {
        SCOPED_TRACE(targetName(target));
        Session session;
        const Kernel& kernel = compileVertex(session, "plainVertex", target);
        const std::vector<layout::VertexInput>& inputs = kernel.vertexInputs;
        // Fields depth first, then the loose parameter; the system value and the output are not inputs.
        ASSERT_EQ(inputs.size(), 5u);
        const char* names[] = {"position", "inner.uv", "inner.id", "instance", "weight"};
        const char* semantics[] = {"POSITION", "TEXCOORD0", "BLENDINDICES", "INSTANCE", "BLENDWEIGHT"};
        const uint32_t locations[] = {0, 1, 2, 3, 7};  // the matrix takes one location per row
        for (size_t i = 0; i < inputs.size(); ++i) {
            EXPECT_EQ(inputs[i].name, names[i]);
            EXPECT_EQ(inputs[i].semantic, semantics[i]);
            EXPECT_EQ(inputs[i].location, locations[i]) << names[i];
            EXPECT_EQ(declaredLocation(kernel.code, inputs[i].name), int(inputs[i].location))
                << names[i] << " in\n" << kernel.code;
        }
        EXPECT_EQ(inputs[2].scalar, ast::ScalarKind::UInt);
        EXPECT_EQ(inputs[3].locationCount, 4u);
        EXPECT_EQ(inputs[3].components, 4u);
        EXPECT_EQ(inputs[4].components, 1u);
    }
}

TEST(VertexInputs, GenericEntryAndLooseParameters) {
    Session session;
    auto module = session.loadModuleFromSource("vertex.slang", kVertex);
    ASSERT_TRUE(module.ok()) << module.message();
    auto flat = session.findType(*module.value(), "Flat");
    ASSERT_TRUE(flat.ok()) << flat.message();
    const Kernel& kernel =
        compileVertex(session, "genericVertex", Target::GlslOpenGL, {SpecializationArg::ofType(flat.value())});
    ASSERT_EQ(kernel.vertexInputs.size(), 2u);
    EXPECT_EQ(kernel.vertexInputs[0].name, "position");
    EXPECT_EQ(kernel.vertexInputs[0].components, 3u);
    EXPECT_EQ(kernel.vertexInputs[1].name, "joints");
    EXPECT_EQ(kernel.vertexInputs[1].scalar, ast::ScalarKind::Int);
    EXPECT_EQ(kernel.vertexInputs[1].location, 1u);
    for (const layout::VertexInput& input : kernel.vertexInputs)
        EXPECT_EQ(declaredLocation(kernel.code, input.name), int(input.location)) << input.name << "\n" << kernel.code;
}

}  // namespace
}  // namespace facet::compiler::testing
