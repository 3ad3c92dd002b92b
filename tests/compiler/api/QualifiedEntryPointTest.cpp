// Entry points named with their scope (Slang's `-entry Type.main`): static methods of structs and functions
// of namespaces, found as `A.b` or `A::b` and listed by entryPoints() under their dotted names; and
// SessionDesc::defaultMatrixLayout (slangc's -matrix-layout-*) reaching both the layout and the code.
#include <gtest/gtest.h>

#include "facet/compiler/Session.h"
#include "facet/glslang/GlslToSpirv.h"

namespace facet::compiler::testing {
namespace {

constexpr const char* kScoped = R"(
RWStructuredBuffer<uint> outputBuffer;
struct Kernels {
    [numthreads(2, 1, 1)]
    static void fill(uint3 id : SV_DispatchThreadID) { outputBuffer[id.x] = id.x + 1; }
    void notStatic() {}
};
namespace Passes {
    namespace Inner {
        [numthreads(1, 1, 1)]
        void clear(uint3 id : SV_DispatchThreadID) { outputBuffer[id.x] = 0; }
    }
}
)";

TEST(QualifiedEntryPoint, StaticMethodsAndNamespaceFunctionsByDottedOrColonNames) {
    Session session;
    auto module = session.loadModuleFromSource("scoped.slang", kScoped);
    ASSERT_TRUE(module.ok()) << module.message();
    for (const char* name : {"Kernels.fill", "Kernels::fill", "Passes.Inner.clear", "Passes::Inner::clear"}) {
        auto entry = session.findEntryPoint(*module.value(), name);
        ASSERT_TRUE(entry.ok()) << name << ": " << entry.message();
        ProgramRequest request;
        request.entryPoints = {entry.value()};
        request.target = Target::Spirv;
        auto program = session.compileProgram(request);
        ASSERT_TRUE(program.ok()) << name << ": " << program.message();
        Status valid = glsl::validateSpirv(program.value()->kernels[0].spirv);
        EXPECT_TRUE(valid.ok()) << valid.message();
    }
    auto withStage = session.findEntryPoint(*module.value(), "Kernels::fill", Stage::Compute);
    EXPECT_TRUE(withStage.ok()) << withStage.message();
    std::vector<std::string> names;
    for (const EntryPointRef& e : session.entryPoints(*module.value())) names.push_back(e.name);
    EXPECT_EQ(names, (std::vector<std::string>{"Kernels.fill", "Passes.Inner.clear"}));
    // Instance methods and unknown names are not entry points.
    EXPECT_FALSE(session.findEntryPoint(*module.value(), "Kernels.notStatic", Stage::Compute).ok());
    EXPECT_FALSE(session.findEntryPoint(*module.value(), "fill").ok());
}

constexpr const char* kMatrices = R"(
cbuffer Params { float2x3 m; };
struct Pair { float2x3 a; row_major float2x3 b; };
StructuredBuffer<Pair> pairs;
RWStructuredBuffer<float> outputBuffer;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    Pair p = pairs[0];
    p.a[1][2] = 5.0;
    outputBuffer[0] = m[1][2] + p.a[1][2] + p.b[0][1];
}
)";

TEST(DefaultMatrixLayout, ColumnMajorReachesLayoutsAndCode) {
    for (MatrixLayout layout : {MatrixLayout::RowMajor, MatrixLayout::ColumnMajor}) {
        SessionDesc desc;
        desc.defaultMatrixLayout = layout;
        Session session(desc);
        auto module = session.loadModuleFromSource("matrices.slang", kMatrices);
        ASSERT_TRUE(module.ok()) << module.message();
        auto entry = session.findEntryPoint(*module.value(), "computeMain");
        ASSERT_TRUE(entry.ok()) << entry.message();
        ProgramRequest request;
        request.entryPoints = {entry.value()};
        request.target = Target::Spirv;
        auto program = session.compileProgram(request);
        ASSERT_TRUE(program.ok()) << program.message();
        const std::string& code = program.value()->kernels[0].code;
        const bool columns = layout == MatrixLayout::ColumnMajor;
        // A column-major cbuffer member is a GLSL row_major member; a column-major struct field is stored
        // transposed and read through transpose(); the row_major field stays as it is.
        EXPECT_EQ(code.find("row_major") != std::string::npos, columns) << code;
        EXPECT_EQ(code.find("transpose(") != std::string::npos, columns) << code;
        Status valid = glsl::validateSpirv(program.value()->kernels[0].spirv);
        EXPECT_TRUE(valid.ok()) << valid.message();
        const layout::ProgramBlock* globals = program.value()->bindings.findBlock(layout::kLooseBlockName);
        ASSERT_NE(globals, nullptr);
    }
}

}  // namespace
}  // namespace facet::compiler::testing
