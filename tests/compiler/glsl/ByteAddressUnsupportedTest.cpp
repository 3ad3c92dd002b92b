// Typed byte-address access that code generation cannot translate exactly: a located E0002 naming it, never
// code that reads an offset twice or a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "Facetc.h"

namespace facet::compiler::driver {
namespace {

FacetcResult compile(const std::string& name, const std::string& body) {
    const std::filesystem::path dir = std::filesystem::path(FACET_TEST_OUTPUT_DIR) / "byte-address-unsupported";
    std::filesystem::create_directories(dir);
    const std::filesystem::path file = dir / (name + ".slang");
    std::ofstream(file, std::ios::binary) << "RWByteAddressBuffer buffer;\nRWStructuredBuffer<uint> outputBuffer;\n"
                                          << "[numthreads(1, 1, 1)] void main() {\n    uint offset = 0;\n"
                                          << body << "\n}\n";
    auto options = parseOptions({file.string(), "-target", "glsl-vk", "-entry", "main", "-stage", "compute"});
    EXPECT_TRUE(options.ok());
    return runFacetc(options.value());
}

/// The body's statement on line 5 has an E0002 naming `what`.
void expectUnsupported(const std::string& name, const std::string& body, const std::string& what) {
    FacetcResult r = compile(name, body);
    EXPECT_FALSE(r.succeeded());
    EXPECT_NE(r.diagnostics.find(name + ".slang:5:"), std::string::npos) << r.diagnostics;
    EXPECT_NE(r.diagnostics.find("error E0002"), std::string::npos) << r.diagnostics;
    EXPECT_NE(r.diagnostics.find(what), std::string::npos) << r.diagnostics;
    EXPECT_EQ(r.diagnostics.find("E0999"), std::string::npos) << r.diagnostics;
}

TEST(ByteAddressUnsupported, TypedLoadWhoseOffsetHasSideEffects) {
    expectUnsupported("load-side-effects", "    outputBuffer[0] = buffer.Load<uint2>(offset++).x;",
                      "a typed byte-address Load<T> whose offset has side effects");
}

TEST(ByteAddressUnsupported, TypedStoreInsideAnExpression) {
    expectUnsupported("store-in-expression", "    bool unused = (buffer.Store<uint2>(0, uint2(1, 2)), true);",
                      "a typed byte-address Store<T> inside an expression");
}

TEST(ByteAddressUnsupported, TypedStoreWithSideEffectsIsAccepted) {
    // As a statement the offset and the value are stored in locals first (that each is evaluated once is
    // checked on the GPU by tests/compute/byte-address-typed.slang).
    FacetcResult r = compile("store-once", "    buffer.Store<uint2>(offset++, uint2(offset, 7));");
    EXPECT_TRUE(r.succeeded()) << r.diagnostics;
}

}  // namespace
}  // namespace facet::compiler::driver
