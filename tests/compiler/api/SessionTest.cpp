// Session: loading modules (files, names, text), entry points, type queries and specialization, block layouts.
#include <gtest/gtest.h>

#include "facet/compiler/Session.h"

namespace facet::compiler::testing {
namespace {

const std::string kPaper = std::string(FACET_SOURCE_DIR) + "/tests/compiler/sema/accept/paper";

SessionDesc paperSession() {
    SessionDesc desc;
    desc.searchPaths = {kPaper};
    return desc;
}

TEST(Session, LoadsAModuleAndItsImportsOnce) {
    Session session(paperSession());
    auto forward = session.loadModuleFromFile(kPaper + "/forward_pass.slang");
    ASSERT_TRUE(forward.ok()) << forward.message();
    auto lights = session.loadModule("lights");
    ASSERT_TRUE(lights.ok()) << lights.message();
    auto again = session.loadModule("lights");
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(lights.value(), again.value());
    EXPECT_EQ(lights.value()->name(), "lights");
}

TEST(Session, ErrorsComeBackFormattedWithALocation) {
    Session session;
    auto bad = session.loadModuleFromSource("bad.slang", "struct S { float x; }\nfloat f(S s) { return s.y; }\n");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.message().find("bad.slang:2:"), std::string::npos) << bad.message();
    EXPECT_NE(bad.message().find("error E"), std::string::npos) << bad.message();
    // The session stays usable after an error.
    auto good = session.loadModuleFromSource("good.slang", "struct T { float x; };\n");
    EXPECT_TRUE(good.ok()) << good.message();
}

TEST(Session, MissingFileAndModuleAreErrors) {
    Session session;
    EXPECT_FALSE(session.loadModuleFromFile("/no/such/file.slang").ok());
    auto missing = session.loadModule("no_such_module");
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.message().find("no_such_module"), std::string::npos) << missing.message();
}

TEST(Session, FindsEntryPointsByAttributeAndByName) {
    Session session(paperSession());
    auto forward = session.loadModuleFromFile(kPaper + "/forward_pass.slang");
    ASSERT_TRUE(forward.ok()) << forward.message();
    std::vector<EntryPointRef> entries = session.entryPoints(*forward.value());
    ASSERT_FALSE(entries.empty());
    auto entry = session.findEntryPoint(*forward.value(), "forwardPass");
    ASSERT_TRUE(entry.ok()) << entry.message();
    EXPECT_EQ(entry.value().stage, Stage::Fragment);
    EXPECT_EQ(entry.value().genericParameterCount, 2u);
    auto none = session.findEntryPoint(*forward.value(), "noSuchEntry");
    ASSERT_FALSE(none.ok());
    EXPECT_NE(none.message().find("noSuchEntry"), std::string::npos);
}

TEST(Session, FindsTypesThroughTheModulesImports) {
    Session session(paperSession());
    auto forward = session.loadModuleFromFile(kPaper + "/forward_pass.slang");
    ASSERT_TRUE(forward.ok()) << forward.message();
    auto point = session.findType(*forward.value(), "PointLight");
    ASSERT_TRUE(point.ok()) << point.message();
    EXPECT_EQ(point.value().name(), "PointLight");
    auto composite = session.findType(*forward.value(), "LightPair<DirectionalLight,LightArray<PointLight,4>>");
    ASSERT_TRUE(composite.ok()) << composite.message();
    EXPECT_EQ(composite.value().name(), "LightPair<DirectionalLight,LightArray<PointLight,4>>");
    // The same type asked twice is the same type.
    auto again = session.findType(*forward.value(), "LightPair<DirectionalLight,LightArray<PointLight,4>>");
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(composite.value().type, again.value().type);
}

TEST(Session, FindsTypesOfAModuleLoadedFromText) {
    Session session;
    auto module = session.loadModuleFromSource("in-memory.slang",
                                               "struct Pair<T> { T a; T b; };\nstruct Item { float x; };\n");
    ASSERT_TRUE(module.ok()) << module.message();
    auto pair = session.findType(*module.value(), "Pair<Item>");
    ASSERT_TRUE(pair.ok()) << pair.message();
    EXPECT_EQ(pair.value().name(), "Pair<Item>");
}

TEST(Session, UnknownTypesAndUnmetBoundsAreErrorsWithALocation) {
    Session session(paperSession());
    auto forward = session.loadModuleFromFile(kPaper + "/forward_pass.slang");
    ASSERT_TRUE(forward.ok()) << forward.message();
    auto unknown = session.findType(*forward.value(), "NoSuchLight");
    ASSERT_FALSE(unknown.ok());
    EXPECT_NE(unknown.message().find("NoSuchLight"), std::string::npos) << unknown.message();
    // Located in the expression itself, in a source named after the query.
    EXPECT_NE(unknown.message().find("<type 'NoSuchLight' in forward_pass>:"), std::string::npos) << unknown.message();
    // float3 is not an ILightEnv.
    auto unmet = session.findType(*forward.value(), "LightArray<float3, 4>");
    EXPECT_FALSE(unmet.ok());
}

TEST(Session, SpecializesAGenericStruct) {
    Session session(paperSession());
    auto forward = session.loadModuleFromFile(kPaper + "/forward_pass.slang");
    ASSERT_TRUE(forward.ok()) << forward.message();
    auto point = session.findType(*forward.value(), "PointLight");
    ASSERT_TRUE(point.ok());
    auto array = session.specializeType(*forward.value(), "LightArray",
                                        {SpecializationArg::ofType(point.value()), SpecializationArg::ofValue(8)});
    ASSERT_TRUE(array.ok()) << array.message();
    EXPECT_EQ(array.value().name(), "LightArray<PointLight,8>");
}

TEST(Session, BlockLayoutOfASpecializedTypeBeforeAnyEntryPoint) {
    Session session(paperSession());
    auto forward = session.loadModuleFromFile(kPaper + "/forward_pass.slang");
    ASSERT_TRUE(forward.ok()) << forward.message();
    auto type = session.findType(*forward.value(), "LightArray<PointLight, 4>");
    ASSERT_TRUE(type.ok()) << type.message();
    auto block = session.parameterBlockLayout(type.value());
    ASSERT_TRUE(block.ok()) << block.message();
    const layout::BlockBindingLayout& layout = *block.value();
    EXPECT_GT(layout.uniformSize, 0u);
    const layout::UniformField* first = layout.findField("lights[0]");
    const layout::UniformField* second = layout.findField("lights[1]");
    ASSERT_NE(first, nullptr);
    ASSERT_NE(second, nullptr);
    // `int count;` then `L lights[N];`: std140 starts an array of structs on 16 bytes.
    EXPECT_EQ(first->offset, 16u);
    EXPECT_EQ(second->offset - first->offset, first->arrayStride ? first->arrayStride : second->offset - first->offset);
    EXPECT_EQ(second->offset % 16, 0u);
    // Asked again: the same object (layouts are cached by type).
    auto again = session.parameterBlockLayout(type.value());
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(block.value(), again.value());
}

}  // namespace
}  // namespace facet::compiler::testing
