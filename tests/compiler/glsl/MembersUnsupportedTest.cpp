// Properties and subscripts (Slang's members with accessors) used in the ways code generation cannot
// translate exactly: each is a located E0002 naming what is not supported, never wrong code or a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "Facetc.h"

namespace facet::compiler::driver {
namespace {

const char* kPrelude = R"(
RWStructuredBuffer<int> outputBuffer;
struct Inner { int a; int b; };
struct Box {
    Inner inner;
    int raw;
    property Inner value { get { return inner; } set { inner = newValue; } }
    property int count { get { return raw; } set { raw = newValue; } }
    __subscript(int i) -> int { ref { int unused = i; return raw; } }
    static property int zero { get { return 0; } }
};
void fill(out int x) { x = 1; }
)";

/// Compiles kPrelude + `body` (the statements of a compute entry point) for Vulkan GLSL.
FacetcResult compileBody(const std::string& name, const std::string& body) {
    const std::filesystem::path dir = std::filesystem::path(FACET_TEST_OUTPUT_DIR) / "members-unsupported";
    std::filesystem::create_directories(dir);
    const std::filesystem::path file = dir / (name + ".slang");
    std::ofstream(file, std::ios::binary) << kPrelude << "[numthreads(1, 1, 1)] void main() {\n    Box b;\n" << body
                                          << "\n}\n";
    auto options = parseOptions({file.string(), "-target", "glsl-vk", "-entry", "main", "-stage", "compute"});
    EXPECT_TRUE(options.ok());
    return runFacetc(options.value());
}

/// The body's last statement (on line 15 + `bodyLine`, after kPrelude and the entry point's first lines)
/// has an E0002 naming `what`.
void expectUnsupported(const std::string& name, const std::string& body, const std::string& what, int bodyLine = 0) {
    FacetcResult r = compileBody(name, body);
    EXPECT_FALSE(r.succeeded());
    EXPECT_NE(r.diagnostics.find(name + ".slang:" + std::to_string(15 + bodyLine) + ":"), std::string::npos) << r.diagnostics;
    EXPECT_NE(r.diagnostics.find("error E0002"), std::string::npos) << r.diagnostics;
    EXPECT_NE(r.diagnostics.find(what), std::string::npos) << r.diagnostics;
    EXPECT_EQ(r.diagnostics.find("E0999"), std::string::npos) << r.diagnostics;
}

TEST(MembersUnsupported, ValueOfAPropertyAssignment) {
    expectUnsupported("assign-value", "    int x = (b.count = 3);", "the value of an assignment to a property");
}

TEST(MembersUnsupported, WritingPartOfAPropertyValue) {
    expectUnsupported("part-write", "    b.value.a = 3;", "assigning to part of a value through the property 'value'");
}

TEST(MembersUnsupported, PropertyAsOutArgument) {
    expectUnsupported("out-arg", "    fill(b.count);", "passing an out argument through the property 'count'");
}

TEST(MembersUnsupported, CompoundAssignmentWithSideEffects) {
    expectUnsupported("side-effects", "    Box boxes[2]; int i = 0;\n    boxes[i++].count += 1;",
                      "whose object or indices have side effects", 1);
}

TEST(MembersUnsupported, RefAccessorWithStatements) {
    expectUnsupported("ref-body", "    b[0] = 2;", "a 'ref' accessor whose body is not one 'return' of a variable");
}

TEST(MembersUnsupported, StaticProperty) {
    expectUnsupported("static-property", "    outputBuffer[0] = Box.zero;", "static properties");
}

TEST(MembersUnsupported, LetMemberOfAStruct) {
    FacetcResult r = compileBody("let-member", "    struct Local { int v; };");
    EXPECT_TRUE(r.succeeded()) << r.diagnostics;
    const std::filesystem::path file = std::filesystem::path(FACET_TEST_OUTPUT_DIR) / "members-unsupported" / "let-field.slang";
    std::ofstream(file, std::ios::binary) << "RWStructuredBuffer<int> o;\nstruct S { let k = 3; int v; };\n"
                                             "[numthreads(1, 1, 1)] void main() { S s; s.v = 1; o[0] = s.v; }\n";
    auto options = parseOptions({file.string(), "-target", "glsl-vk", "-entry", "main", "-stage", "compute"});
    ASSERT_TRUE(options.ok());
    FacetcResult f = runFacetc(options.value());
    EXPECT_FALSE(f.succeeded());
    EXPECT_NE(f.diagnostics.find("let-field.slang:2:12: error E0002"), std::string::npos) << f.diagnostics;
    EXPECT_NE(f.diagnostics.find("a 'let' member of a struct"), std::string::npos) << f.diagnostics;
}

}  // namespace
}  // namespace facet::compiler::driver
