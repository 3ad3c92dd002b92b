// Interfaces, conformance, associated types, generics checked at their definition, generic value parameters,
// extensions of structs and interfaces; and the paper's listings as one complete module.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "SemaTestUtil.h"

namespace facet::compiler::testing {
namespace {

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(Generics, PaperListingsCheckWithoutErrors) {
    std::string path = std::string(FACET_SOURCE_DIR) + "/tests/compiler/sema/accept/paper-listings.slang";
    std::string text = readFile(path);
    ASSERT_FALSE(text.empty()) << path;
    auto c = checkSource(text, "paper-listings.slang");
    EXPECT_EQ(c->diagnostics(), "");
    size_t total = 0;
    EXPECT_EQ(c->untypedExprs(&total), 0u);
    EXPECT_GT(total, 200u);
}

// The type the checker gave the initializer of the variable named `name`.
std::string initType(Checked& c, std::string_view name) {
    std::string found = "<not found>";
    ast::walkPreorder(*c.module, [&](const ast::Node& n) {
        if (auto* v = n.as<ast::VarDecl>(); v && v->name.text() == name && v->init && v->init->type)
            found = ast::typeName(v->init->type);
    });
    return found;
}

std::string declType(Checked& c, std::string_view name) {
    std::string found = "<not found>";
    ast::walkPreorder(*c.module, [&](const ast::Node& n) {
        if (auto* v = n.as<ast::VarDeclBase>(); v && v->name.text() == name && v->checked && v->checked->type)
            found = ast::typeName(v->checked->type);
    });
    return found;
}

TEST(Generics, PaperListingTypesAreTheSymbolicOnes) {
    auto c = checkSource(readFile(std::string(FACET_SOURCE_DIR) + "/tests/compiler/sema/accept/paper-listings.slang"));
    EXPECT_EQ(declType(*c, "pattern"), "M.Pattern");       // an associated type of a type parameter
    EXPECT_EQ(initType(*c, "pattern"), "M.Pattern");       // evalPattern's result, seen through the bound
    EXPECT_EQ(declType(*c, "material"), "ParameterBlock<M>");
    EXPECT_EQ(initType(*c, "p"), "PointLight");            // LightArray<PointLight,16>.lights[3], substituted
    EXPECT_EQ(declType(*c, "env"), "LightPair<DirectionalLight,LightArray<PointLight,16>>");
    EXPECT_EQ(declType(*c, "lights"), "ParameterBlock<L>");
}

TEST(Generics, GenericInterfacesSubstituteTheirArguments) {
    auto c = checkSource("interface IGen<T> { T get(); }\n"
                         "struct G : IGen<float> { float get() { return 1; } }\n"
                         "float h<U : IGen<float> >(U u) { return u.get(); }\n"
                         "T k<T, U : IGen<T> >(U u) { return u.get(); }\n"
                         "float use() { G g; return h(g) + k<float, G>(g); }\n");
    EXPECT_EQ(c->diagnostics(), "");
    // A witness with the unsubstituted signature does not conform.
    EXPECT_EQ(checkSource("interface IGen<T> { T get(); }\nstruct G : IGen<float> { int get() { return 1; } }\n")->codes(), "E0401");
}

TEST(Generics, VectorDimensionsFromValueParameters) {
    auto c = checkSource("float m<let N : int>(vector<float, N> v) { return dot(v, v); }\n"
                         "vector<float, N> s<let N : int>(vector<float, N> v) { return v * 2; }\n"
                         "float use() { float3 a = s(float3(1, 2, 3)); return m(a) + m<4>(float4(0, 0, 0, 1)); }\n");
    EXPECT_EQ(c->diagnostics(), "");
    EXPECT_EQ(initType(*c, "a"), "float3");  // N inferred as 3, substituted in the result
    EXPECT_EQ(checkSource("float m<let N : int>(vector<float, N> v, float3 w) { return dot(v, w); }\n")->codes(), "E0306");
    EXPECT_EQ(checkSource("int n = 2;\nvector<float, n> v;\n")->codes(), "E0313");
    EXPECT_EQ(checkSource("vector<float, 5> v;\n")->codes(), "E0313");
}

TEST(Generics, StringLiteralsAreStrings) {
    auto c = checkSource("string name() { string s = \"probe\"; return s; }\n");
    EXPECT_EQ(c->diagnostics(), "");
    EXPECT_EQ(initType(*c, "s"), "string");
}

TEST(Generics, MissingReturnIsAWarning) {
    auto c = checkSource("float f(int x) { if (x > 0) return 1; }\n"
                         "float g(int x) { while (true) { if (x > 0) return 1; } }\n"
                         "float h(int x) { switch (x) { case 0: return 1; default: discard; } }\n"
                         "float k(int x) { for (;;) { if (x > 0) break; } }\n");
    EXPECT_EQ(c->codes(), "E0319 E0319");  // f and k; g loops until it returns, h discards otherwise
    EXPECT_FALSE(c->sink.hasErrors());
}

const char* kBxdf = R"(
struct SurfaceGeometry { float3 n; };
interface IBxDF { float3 eval(float3 wo, float3 wi); };
interface IMaterial { associatedtype Pattern : IBxDF; Pattern evalPattern(SurfaceGeometry g); };
struct Lambertian : IBxDF { float3 albedo; float3 eval(float3 wo, float3 wi) { return albedo; } };
)";

std::string withBxdf(const std::string& rest) { return std::string(kBxdf) + rest; }

TEST(Generics, BodiesAreCheckedAtTheDefinitionAgainstTheirBounds) {
    // Nothing instantiates these; the errors are in the generic bodies themselves.
    auto c = checkSource(withBxdf("float3 f<B : IBxDF>(B b) { return b.sample(float3(0, 0, 1)); }\n"));
    EXPECT_EQ(c->codes(), "E0403");
    c = checkSource(withBxdf("float3 f<T>(T t) { return t.eval(float3(0, 0, 1), float3(0, 0, 1)); }\n"));
    EXPECT_EQ(c->codes(), "E0403");
    // The bound's methods check their arguments too.
    c = checkSource(withBxdf("float3 f<B : IBxDF>(B b) { return b.eval(1); }\n"));
    EXPECT_EQ(c->codes(), "E0306");
    // And what they return is typed: eval yields float3, which does not convert to a struct.
    c = checkSource(withBxdf("Lambertian f<B : IBxDF>(B b) { return b.eval(float3(0,0,0), float3(0,0,0)); }\n"));
    EXPECT_EQ(c->codes(), "E0304");
    // A type parameter is no concrete type: a Lambertian field is not visible through B.
    c = checkSource(withBxdf("float3 f<B : IBxDF>(B b) { return b.albedo; }\n"));
    EXPECT_EQ(c->codes(), "E0403");
}

TEST(Generics, AssociatedTypesThroughBounds) {
    auto ok = checkSource(withBxdf(R"(
float3 shade<M : IMaterial>(M m, SurfaceGeometry g) {
    M.Pattern p = m.evalPattern(g);
    return p.eval(g.n, g.n);
}
)"));
    EXPECT_EQ(ok->diagnostics(), "");
    // Only IBxDF's operations are available on M.Pattern.
    auto bad = checkSource(withBxdf(R"(
float3 shade<M : IMaterial>(M m, SurfaceGeometry g) {
    M.Pattern p = m.evalPattern(g);
    return p.albedo;
}
)"));
    EXPECT_EQ(bad->codes(), "E0403");
    auto missing = checkSource(withBxdf("void f<M : IMaterial>() { M.Colour c; }\n"));
    EXPECT_EQ(missing->codes(), "E0403");
}

TEST(Generics, ConformanceNamesTypeInterfaceAndRequirement) {
    auto c = checkSource(withBxdf("struct Broken : IBxDF { float3 eval(float3 wo) { return wo; } };\n"));
    ASSERT_EQ(c->codes(), "E0401");
    const Diagnostic& d = c->sink.diagnostics()[0];
    EXPECT_EQ(d.message, "type 'Broken' does not conform to interface 'IBxDF': missing method 'eval'");
    ASSERT_EQ(d.notes.size(), 2u);
    EXPECT_EQ(d.notes[0].message, "requirement 'eval' declared here");
    EXPECT_EQ(d.notes[1].message, "'eval' here has a different signature");
    // A missing associated type, and one whose witness does not meet its bound.
    c = checkSource(withBxdf("struct M1 : IMaterial { Lambertian evalPattern(SurfaceGeometry g) { Lambertian l; return l; } };\n"));
    EXPECT_EQ(c->codes(), "E0401");
    c = checkSource(withBxdf("struct NotBxdf { float x; };\nstruct M2 : IMaterial { typedef NotBxdf Pattern; NotBxdf evalPattern(SurfaceGeometry g) { NotBxdf n; return n; } };\n"));
    EXPECT_EQ(c->codes(), "E0404");
    // A nested struct satisfies an associated type too.
    c = checkSource(withBxdf("struct M3 : IMaterial { struct Pattern : IBxDF { float3 eval(float3 a, float3 b) { return a; } }; Pattern evalPattern(SurfaceGeometry g) { Pattern p; return p; } };\n"));
    EXPECT_EQ(c->diagnostics(), "");
}

TEST(Generics, InterfaceInheritanceStaticRequirementsAndThis) {
    auto c = checkSource(R"(
interface IShape { float area(); };
interface ISolid : IShape { float volume(); static This unit(); };
struct Cube : ISolid {
    float side;
    float area() { return 6 * side * side; }
    float volume() { return side * side * side; }
    static Cube unit() { Cube c; c.side = 1; return c; }
};
float total<S : ISolid>(S s) { S u = S.unit(); return s.area() + s.volume() + u.volume(); }
static Cube cube;
static float t = total(cube);
)");
    EXPECT_EQ(c->diagnostics(), "");
    EXPECT_EQ(initType(*c, "t"), "float");
    // A non-static requirement cannot be called on the type parameter itself.
    c = checkSource("interface IShape { float area(); };\nfloat f<S : IShape>() { return S.area(); }\n");
    EXPECT_EQ(c->codes(), "E0318");
    // The inherited requirement is enforced too.
    c = checkSource("interface IShape { float area(); };\ninterface ISolid : IShape { float volume(); };\nstruct Ball : ISolid { float volume() { return 1; } };\n");
    EXPECT_EQ(c->codes(), "E0401");
}

TEST(Generics, InferenceExplicitArgumentsAndBoundsAtCalls) {
    auto c = checkSource(withBxdf(R"(
T identity<T>(T x) { return x; }
float3 evalAny<B : IBxDF>(B b) { return b.eval(float3(0, 0, 1), float3(0, 0, 1)); }
float sumAll<let N : int>(float values[N]) { float s = 0; for (int i = 0; i < N; i++) s += values[i]; return s; }
struct NotBxdf { float x; };
void use() {
    Lambertian l;
    float3 a = evalAny(l);
    float3 b = evalAny<Lambertian>(l);
    float c = identity(1.5);
    float arr[4];
    float d = sumAll(arr);
}
)"));
    EXPECT_EQ(c->diagnostics(), "");
    EXPECT_EQ(initType(*c, "c"), "float");
    EXPECT_EQ(initType(*c, "d"), "float");
    // The inferred arguments are recorded for specialization: evalAny(l) with B = Lambertian,
    // sumAll(arr) with N = 4, and the intrinsic a call resolved to.
    std::vector<std::string> inferred;
    std::string intrinsics;
    ast::walkPreorder(*c->module, [&](const ast::Node& n) {
        auto* call = n.as<ast::CallExpr>();
        if (!call) return;
        for (const ast::GenericArg& a : c->checker->genericArguments(call))
            inferred.push_back(a.type ? ast::typeName(a.type) : std::to_string(a.value.value));
        if (c->checker->resolvedIntrinsic(call)) intrinsics += "i";
    });
    EXPECT_EQ(inferred, (std::vector<std::string>{"Lambertian", "Lambertian", "float", "4"}));
    EXPECT_EQ(intrinsics, "");  // no intrinsic is called here
    auto bad = checkSource(withBxdf(R"(
float3 evalAny<B : IBxDF>(B b) { return b.eval(float3(0, 0, 1), float3(0, 0, 1)); }
struct NotBxdf { float x; };
void use() { NotBxdf n; float3 a = evalAny(n); }
)"));
    EXPECT_EQ(bad->codes(), "E0404");
}

TEST(Generics, GenericStructsWithValueParameters) {
    auto c = checkSource(R"(
interface ILight { float3 power(); };
struct Spot : ILight { float3 p; float3 power() { return p; } };
struct LightArray<L : ILight, let N : int> {
    L lights[N];
    float3 total() { float3 s = 0; for (int i = 0; i < N; i++) s += lights[i].power(); return s; }
};
static LightArray<Spot, 8> arr;
static float3 t = arr.total();
static Spot first = arr.lights[0];
)");
    EXPECT_EQ(c->diagnostics(), "");
    EXPECT_EQ(declType(*c, "arr"), "LightArray<Spot,8>");
    EXPECT_EQ(initType(*c, "first"), "Spot");
    EXPECT_EQ(checkSource("interface I {};\nstruct A<T : I> { T x; };\nstatic A<float> a;\n")->codes(), "E0404");
    EXPECT_EQ(checkSource("struct A<let N : int> { float x[N]; };\nfloat n;\nstatic A<n> a;\n")->codes(), "E0313");
}

TEST(Generics, WhereClausesAndPrefixGenerics) {
    auto c = checkSource(withBxdf(R"(
float3 viaWhere<B>(B b) where B : IBxDF { return b.eval(float3(0, 0, 1), float3(0, 0, 1)); }
__generic<B : IBxDF>
float3 viaPrefix(B b) { return b.eval(float3(0, 0, 1), float3(0, 0, 1)); }
)"));
    EXPECT_EQ(c->diagnostics(), "");
}

TEST(Extensions, AddMethodsAndConformancesToStructs) {
    auto c = checkSource(R"(
interface IScaled { float scaled(float k); };
struct Meter { float v; };
extension Meter : IScaled { float scaled(float k) { return v * k; } };
float use<S : IScaled>(S s) { return s.scaled(2); }
static Meter m;
static float a = m.scaled(3);
static float b = use(m);
)");
    EXPECT_EQ(c->diagnostics(), "");
    EXPECT_EQ(initType(*c, "a"), "float");
    // Without the extension, Meter neither has the method nor conforms.
    c = checkSource("interface IScaled { float scaled(float k); };\nstruct Meter { float v; };\nfloat use<S : IScaled>(S s) { return s.scaled(2); }\nstatic Meter m;\nstatic float b = use(m);\n");
    EXPECT_EQ(c->codes(), "E0404");
}

TEST(Extensions, ExtendingAnInterfaceBindsEveryConformingType) {
    const char* base = R"(
struct QuadLight { float3 intensity; };
interface IBxDF { float3 eval(float3 wo, float3 wi); };
interface IAcceptQuadLight { float3 acceptQuadLight(QuadLight light); };
extension IBxDF : IAcceptQuadLight {}
struct Lambertian : IBxDF { float3 albedo; float3 eval(float3 wo, float3 wi) { return albedo; } };
float3 lit<B : IBxDF>(B b, QuadLight q) { return b.acceptQuadLight(q); }
)";
    // Lambertian lacks acceptQuadLight: the interface's extension made it a requirement.
    auto c = checkSource(base);
    ASSERT_EQ(c->codes(), "E0401");
    EXPECT_NE(c->sink.diagnostics()[0].message.find("'IAcceptQuadLight': missing method 'acceptQuadLight'"), std::string::npos);
    // Extending Lambertian with it satisfies the requirement; the generic body could already call it.
    c = checkSource(std::string(base) + "extension Lambertian : IAcceptQuadLight { float3 acceptQuadLight(QuadLight q) { return albedo * q.intensity; } };\n");
    EXPECT_EQ(c->diagnostics(), "");
}

// Slang reads a ParameterBlock<T> or ConstantBuffer<T> as its T: initializers, arguments, and the inference of
// a bounded generic parameter, which takes the element (no block type conforms to an interface).
TEST(Blocks, ConvertToTheirElementAndInferItForBoundedParameters) {
    auto c = checkSource(R"(
interface IShade { float shade(); };
struct Flat : IShade { float v; float shade() { return v; } };
struct Other { float w; };
ParameterBlock<Flat> gFlat;
ConstantBuffer<Other> gOther;
float takesFlat(Flat f) { return f.v; }
float takesAny<S : IShade>(S s) { return s.shade(); }
float takesUnbounded<T>(T t) { return 0.0; }
float use() {
    Flat copy = gFlat;
    Other other = gOther;
    float inferred = takesAny(gFlat);
    return copy.v + other.w + takesFlat(gFlat) + inferred + takesUnbounded(gFlat);
}
)");
    EXPECT_EQ(c->diagnostics(), "");
    EXPECT_EQ(initType(*c, "copy"), "ParameterBlock<Flat>");
    EXPECT_EQ(declType(*c, "copy"), "Flat");
    EXPECT_EQ(c->untypedExprs(), 0u);
}

TEST(Blocks, DoNotConvertToAnotherType) {
    auto c = checkSource(R"(
struct Flat { float v; };
struct Other { float w; };
ParameterBlock<Flat> gFlat;
float takesOther(Other o) { return o.w; }
float use() {
    Other wrong = gFlat;
    return takesOther(gFlat);
}
)");
    EXPECT_EQ(c->codes(), "E0304 E0306") << c->diagnostics();
    EXPECT_NE(c->diagnostics().find("cannot convert 'ParameterBlock<Flat>' to 'Other' in initializer"),
              std::string::npos)
        << c->diagnostics();
}

}  // namespace
}  // namespace facet::compiler::testing
