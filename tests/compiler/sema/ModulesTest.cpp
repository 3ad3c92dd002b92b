// Modules: `import` makes another module's declarations visible, each module is checked once (its types are
// shared, so a struct from a module is the same type in every importer), and what it extends applies.
#include <gtest/gtest.h>

#include "SemaTestUtil.h"

namespace facet::compiler::testing {
namespace {

const ModuleSources kModules = {
    {"bxdf", {"bxdf.slang", "interface IBxDF { float3 eval(float3 wo, float3 wi); };\n"
                            "struct Lambertian : IBxDF { float3 albedo; float3 eval(float3 a, float3 b) { return albedo; } };\n"}},
    {"lights.point", {"lights/point.slang", "import bxdf;\nstruct PointLight { float3 p; float3 shade<B : IBxDF>(B b) { return b.eval(p, p); } };\n"}},
    {"scaled", {"scaled.slang", "import bxdf;\ninterface IScaled { float k(); };\nextension Lambertian : IScaled { float k() { return 2; } };\n"}},
};

TEST(Modules, ImportMakesDeclarationsVisible) {
    auto c = checkSource("import bxdf;\nimport lights.point;\n"
                         "float3 f(PointLight l, Lambertian b) { return l.shade(b); }\n",
                         "main.slang", kModules);
    EXPECT_EQ(c->diagnostics(), "");
    EXPECT_EQ(c->loads, 2);  // bxdf is imported twice (here and by lights.point) but loaded and checked once
}

TEST(Modules, WithoutTheImportTheNamesAreUndeclared) {
    auto c = checkSource("float3 f(PointLight l) { return l.p; }\n", "main.slang", kModules);
    EXPECT_EQ(c->codes(), "E0301");
}

TEST(Modules, ExtensionsInAnImportedModuleApply) {
    auto c = checkSource("import bxdf;\nimport scaled;\nfloat f(Lambertian b) { return b.k(); }\n"
                         "float g<S : IScaled>(S s) { return s.k(); }\nfloat h(Lambertian b) { return g(b); }\n",
                         "main.slang", kModules);
    EXPECT_EQ(c->diagnostics(), "");
}

TEST(Modules, MissingModuleAndCycle) {
    EXPECT_EQ(checkSource("import nowhere;\n", "main.slang", kModules)->codes(), "E0501");
    ModuleSources cyc = {{"a", {"a.slang", "import b;\n"}}, {"b", {"b.slang", "import a;\n"}}};
    EXPECT_EQ(checkSource("import a;\n", "main.slang", cyc)->codes(), "E0502");
}

TEST(Modules, PlainImportDoesNotReexportButExportedImportDoes) {
    ModuleSources m = {
        {"base", {"base.slang", "float baseFn() { return 1; }\n"}},
        {"plain", {"plain.slang", "import base;\nfloat plainFn() { return baseFn(); }\n"}},
        {"reexp", {"reexp.slang", "__exported import base;\nfloat reexpFn() { return baseFn(); }\n"}},
    };
    // plain's own declarations are visible; what it imported is not.
    EXPECT_EQ(checkSource("import plain;\nfloat f() { return plainFn() + baseFn(); }\n", "main.slang", m)->codes(), "E0301");
    auto c = checkSource("import reexp;\nimport plain;\nfloat f() { return reexpFn() + baseFn() + plainFn(); }\n", "main.slang", m);
    EXPECT_EQ(c->diagnostics(), "");
    EXPECT_EQ(c->loads, 3);  // base is reached twice, loaded and checked once
}

TEST(Modules, IncludedFilesShareTheModulesScope) {
    ModuleSources m = {
        {"part.slang", {"part.slang", "implementing mat;\nfloat partFn() { return topFn() * 2; }\n"}},
        {"other.slang", {"other.slang", "implementing lights;\nfloat o() { return 1; }\n"}},
        {"bare.slang", {"bare.slang", "float b() { return 1; }\n"}},
    };
    auto c = checkSource("module mat;\n__include \"part.slang\";\n__include part;\nfloat topFn() { return 1; }\n"
                         "float g() { return partFn(); }\n", "mat.slang", m);
    EXPECT_EQ(c->diagnostics(), "");  // the same part twice (two spellings) is collected once
    EXPECT_EQ(checkSource("module mat;\n__include \"missing.slang\";\n", "mat.slang", m)->codes(), "E0503");
    EXPECT_EQ(checkSource("module mat;\n__include \"other.slang\";\n", "mat.slang", m)->codes(), "E0504");
    EXPECT_EQ(checkSource("module mat;\n__include \"bare.slang\";\n", "mat.slang", m)->codes(), "E0504");
}

}  // namespace
}  // namespace facet::compiler::testing
