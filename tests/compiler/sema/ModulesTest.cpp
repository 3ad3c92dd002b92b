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

}  // namespace
}  // namespace facet::compiler::testing
