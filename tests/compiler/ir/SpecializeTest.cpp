// Specialization through the driver: what it resolves, what it caches, and the errors it gives instead of
// generic code reaching a target.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "Facetc.h"

namespace facet::compiler::driver {
namespace {

FacetcResult runSource(const std::string& name, const std::string& source, std::vector<std::string> extra) {
    const std::filesystem::path dir = std::filesystem::path(FACET_TEST_OUTPUT_DIR) / "specialize";
    std::filesystem::create_directories(dir);
    const std::filesystem::path file = dir / (name + ".slang");
    std::ofstream(file, std::ios::binary) << source;
    extra.insert(extra.begin(), {file.string(), "--emit=ir"});
    auto options = parseOptions(extra);
    EXPECT_TRUE(options.ok());
    return runFacetc(options.value());
}

size_t count(const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

const char* kLights = R"(
interface IBxDF { float3 eval(float3 wi); };
interface ILight { float3 shade<B : IBxDF>(B b, float3 n); };
struct Diffuse : IBxDF { float3 color; float3 eval(float3 wi) { return color; } };
struct Point : ILight {
    float3 position;
    float3 shade<B : IBxDF>(B b, float3 n) { return b.eval(normalize(position)) * saturate(dot(n, position)); }
};
struct Pair<H : ILight, T : ILight> : ILight {
    H head; T tail;
    float3 shade<B : IBxDF>(B b, float3 n) { return head.shade(b, n) + tail.shade(b, n); }
};
struct NotALight { float x; };
RWStructuredBuffer<float> outputBuffer;
[numthreads(1, 1, 1)]
void computeMain<L : ILight>(uniform ParameterBlock<L> lights) {
    Diffuse d; d.color = float3(1, 1, 1);
    outputBuffer[0] = lights.shade(d, float3(0, 0, 1)).x;
}
)";

TEST(Specialize, SharesOneSpecializationPerArgumentList) {
    FacetcResult r = runSource("shared", kLights, {"-entry", "computeMain", "-specialize", "Pair<Point,Pair<Point,Point>>"});
    ASSERT_TRUE(r.succeeded()) << r.diagnostics;
    EXPECT_EQ(count(r.output, "func @Point.shade<Diffuse>("), 1u) << r.output;
    EXPECT_EQ(count(r.output, "func @Pair.shade<Point,Point,Diffuse>("), 1u);
    EXPECT_EQ(count(r.output, "func @Pair.shade<Point,Pair<Point,Point>,Diffuse>("), 1u);
    EXPECT_EQ(count(r.output, "witness_call"), 0u);
    // The outer pair calls it for its head, the inner Pair<Point,Point> for head and tail.
    EXPECT_EQ(count(r.output, "(call @Point.shade<Diffuse>"), 3u);
}

TEST(Specialize, ArgumentThatMissesTheBoundIsAnError) {
    FacetcResult r = runSource("bound", kLights, {"-entry", "computeMain", "-specialize", "NotALight"});
    EXPECT_FALSE(r.succeeded());
    EXPECT_NE(r.diagnostics.find("type 'NotALight' does not conform to 'ILight'"), std::string::npos) << r.diagnostics;
    EXPECT_NE(r.diagnostics.find("bound.slang:"), std::string::npos) << "the error points at the entry point";
}

TEST(Specialize, WrongArgumentCountIsAnError) {
    FacetcResult r = runSource("count", kLights, {"-entry", "computeMain", "-specialize", "Point,Point"});
    EXPECT_FALSE(r.succeeded());
    EXPECT_NE(r.diagnostics.find("error E0004: the program's entry points take 1 specialization argument(s) "
                                 "(computeMain 1), 2 given"),
              std::string::npos)
        << r.diagnostics;
}

TEST(Specialize, UnknownArgumentTypeHasALocation) {
    FacetcResult r = runSource("unknown", kLights, {"-entry", "computeMain", "-specialize", "Pair<Point,Nope>"});
    EXPECT_FALSE(r.succeeded());
    // Located in the argument's own text: the line after the query's first, at the column of `Nope`.
    EXPECT_NE(r.diagnostics.find("<type 'Pair<Point,Nope>' in unknown>:2:12: error"), std::string::npos) << r.diagnostics;
    EXPECT_NE(r.diagnostics.find("'Nope'"), std::string::npos) << r.diagnostics;
}

TEST(Specialize, GenericRecursionStopsAtTheDepthLimit) {
    const char* source = R"(
interface IV { float v(); };
struct Leaf : IV { float x; float v() { return x; } };
struct Wrap<T : IV> : IV { T inner; float v() { return inner.v(); } };
float grow<T : IV>(T x, int n) {
    if (n == 0) return x.v();
    Wrap<T> w; w.inner = x;
    return grow(w, n - 1);
}
RWStructuredBuffer<float> outputBuffer;
[numthreads(1, 1, 1)]
void computeMain() { Leaf l; l.x = 1; outputBuffer[0] = grow(l, 3); }
)";
    FacetcResult r = runSource("recursion", source, {"-entry", "computeMain"});
    EXPECT_FALSE(r.succeeded());
    EXPECT_NE(r.diagnostics.find("nest deeper than 64"), std::string::npos) << r.diagnostics;
}

TEST(Specialize, TestsOfGenericValuesFoldToTheTakenBranch) {
    // A feature bit of a `let` parameter is constant once specialized: only the branch taken survives, so a
    // variant has none of the code (here: the texture sample) of the other.
    const char* source = R"(
struct Material<let kFeatures : int> {
    Texture2D tex; SamplerState s; float3 color;
    float3 albedo(float2 uv) {
        if ((kFeatures & 2) != 0) return color * tex.SampleLevel(s, uv, 0).rgb;
        else return color * 0.25;
    }
};
static const int kBit = 4;
RWStructuredBuffer<float> outputBuffer;
[numthreads(1, 1, 1)]
void computeMain<let K : int>(uniform ParameterBlock<Material<K> > m) {
    outputBuffer[0] = m.albedo(float2(0.5, 0.5)).x;
    if ((K & kBit) == 0) outputBuffer[1] = 7.0;
}
)";
    FacetcResult on = runSource("fold-on", source, {"-entry", "computeMain", "-specialize", "2"});
    ASSERT_TRUE(on.succeeded()) << on.diagnostics;
    EXPECT_NE(on.output.find("SampleLevel"), std::string::npos) << on.output;
    EXPECT_EQ(on.output.find("0.25"), std::string::npos) << on.output;
    EXPECT_NE(on.output.find("7.0:float"), std::string::npos) << on.output;
    FacetcResult off = runSource("fold-off", source, {"-entry", "computeMain", "-specialize", "4"});
    ASSERT_TRUE(off.succeeded()) << off.diagnostics;
    EXPECT_EQ(off.output.find("SampleLevel"), std::string::npos) << off.output;
    EXPECT_NE(off.output.find("0.25"), std::string::npos) << off.output;
    EXPECT_EQ(off.output.find("7.0:float"), std::string::npos) << off.output;
}

TEST(Specialize, UnknownEntryPointIsAnError) {
    FacetcResult r = runSource("noentry", kLights, {"-entry", "nothere"});
    EXPECT_FALSE(r.succeeded());
    EXPECT_NE(r.diagnostics.find("no entry point named 'nothere'"), std::string::npos) << r.diagnostics;
}

}  // namespace
}  // namespace facet::compiler::driver
