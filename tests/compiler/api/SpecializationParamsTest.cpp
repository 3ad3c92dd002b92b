// The compiler API's specialization parameters (Slang's order): interface-typed globals and type_params
// first, in declaration order, then each entry point's generic parameters (its own, then its interface-typed
// uniform parameters). Specialized, each parameter is laid out as its argument; CompiledProgram reports them.
#include <gtest/gtest.h>

#include "facet/compiler/Session.h"

namespace facet::compiler::testing {
namespace {

constexpr const char* kProgram = R"(
interface IShape { float area(); }
struct Square : IShape { float side; float area() { return side * side; } }
struct Disc : IShape { float r; float k; float area() { return 3.0 * r * r * k; } }
type_param T : IShape;
IShape gShape;
uniform float gBias;
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain<let N : int>(uniform IShape extra) {
    T t;
    outputBuffer[0] = gShape.area() + gBias + extra.area() * N + t.area();
}
)";

struct Fixture {
    Session session;
    Module* module = nullptr;
    EntryPointRef entry;
    TypeRef square, disc;
};

void load(Fixture& f) {
    auto module = f.session.loadModuleFromSource("shapes.slang", kProgram);
    ASSERT_TRUE(module.ok()) << module.message();
    f.module = module.value();
    auto entry = f.session.findEntryPoint(*f.module, "computeMain");
    ASSERT_TRUE(entry.ok()) << entry.message();
    f.entry = entry.value();
    f.square = f.session.findType(*f.module, "Square").value();
    f.disc = f.session.findType(*f.module, "Disc").value();
}

TEST(SpecializationParams, GlobalsFirstThenTheEntryPoints) {
    Fixture f;
    load(f);
    // N, then the uniform parameter `extra`.
    EXPECT_EQ(f.entry.genericParameterCount, 2u);
    ProgramRequest request;
    request.entryPoints = {f.entry};
    request.target = Target::GlslOpenGL;
    request.args = {SpecializationArg::ofType(f.square), SpecializationArg::ofType(f.disc), SpecializationArg::ofValue(2),
                    SpecializationArg::ofType(f.square)};
    auto program = f.session.compileProgram(request);
    ASSERT_TRUE(program.ok()) << program.message();
    const auto& params = program.value()->specializationParams;
    ASSERT_EQ(params.size(), 3u);
    EXPECT_EQ(params[0].name, "T");
    EXPECT_TRUE(params[0].isTypeParam);
    EXPECT_EQ(params[0].argument, "Square");
    EXPECT_EQ(params[1].name, "gShape");
    EXPECT_EQ(params[1].interfaces, std::vector<std::string>{"IShape"});
    EXPECT_EQ(params[1].argument, "Disc");
    EXPECT_EQ(params[2].name, "extra");
    EXPECT_EQ(params[2].entryPoint, 0);
    EXPECT_EQ(params[2].argument, "Square");
    // gShape's Disc data follows gBias (pending data), then the entry's `extra`.
    const layout::ProgramBlock* globals = program.value()->bindings.findBlock(layout::kLooseBlockName);
    ASSERT_NE(globals, nullptr);
    std::vector<std::string> withData;
    const layout::TypeLayout* shape = nullptr;
    for (const layout::TypeLayout& field : globals->layout.data.fields) {
        if (!field.hasData) continue;
        withData.push_back(field.name);
        if (field.name == "gShape") shape = &field;
    }
    EXPECT_EQ(withData, (std::vector<std::string>{"gBias", "gShape", "extra"}));
    ASSERT_NE(shape, nullptr);
    EXPECT_EQ(shape->offset, 16u);
    EXPECT_EQ(shape->size, 16u);  // two floats, a std140 struct rounded up to 16
    const std::string& code = program.value()->kernels.at(0).code;
    EXPECT_NE(code.find("Disc gShape;"), std::string::npos) << code;
    EXPECT_NE(code.find("Square extra;"), std::string::npos) << code;
}

TEST(SpecializationParams, UnspecializedIsAnErrorForATargetAndALayoutWithoutCode) {
    Fixture f;
    load(f);
    ProgramRequest request;
    request.entryPoints = {f.entry};
    request.target = Target::Spirv;
    auto compiled = f.session.compileProgram(request);
    ASSERT_FALSE(compiled.ok());
    EXPECT_NE(compiled.message().find("error E0421: shader parameter 'gShape' of interface type 'IShape'"),
              std::string::npos)
        << compiled.message();
    // N is the entry's own generic parameter: without it even the layout needs arguments.
    request.code.generateCode = false;
    EXPECT_FALSE(f.session.compileProgram(request).ok());
}

TEST(SpecializationParams, WrongArgumentsAreLocatedAtTheParameter) {
    Fixture f;
    load(f);
    ProgramRequest request;
    request.entryPoints = {f.entry};
    request.target = Target::GlslVulkan;
    request.args = {SpecializationArg::ofType(f.square), SpecializationArg::ofValue(3), SpecializationArg::ofValue(2),
                    SpecializationArg::ofType(f.square)};
    auto compiled = f.session.compileProgram(request);
    ASSERT_FALSE(compiled.ok());
    EXPECT_NE(compiled.message().find("shapes.slang:6:8: error E0423"), std::string::npos) << compiled.message();
    request.args.pop_back();
    compiled = f.session.compileProgram(request);
    ASSERT_FALSE(compiled.ok());
    EXPECT_NE(compiled.message().find("error E0004: the program takes 4 specialization argument(s)"), std::string::npos)
        << compiled.message();
}

}  // namespace
}  // namespace facet::compiler::testing
