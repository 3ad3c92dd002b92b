// The Session's caches cannot go stale: a block's layout and GL texture units fetched before and after
// unrelated type queries and compiles are the same, a query asked again allocates nothing new, and a program
// compiled again after such queries is the cached one (the IR was not lowered again).
#include <gtest/gtest.h>

#include <malloc.h>

#include "facet/compiler/Session.h"

namespace facet::compiler::testing {
namespace {

const std::string kPaper = std::string(FACET_SOURCE_DIR) + "/tests/compiler/sema/accept/paper";

/// Everything of a block layout a renderer depends on, as text: offsets, bindings, GL indices and units.
std::string describe(const layout::BlockBindingLayout& block) {
    std::string text = block.name + " size " + std::to_string(block.uniformSize) + "\n";
    for (const layout::UniformField& f : block.uniformFields)
        text += "field " + f.path + " @" + std::to_string(f.offset) + "\n";
    for (const layout::SlotLayout& s : block.slots)
        text += "slot " + s.name + " vk " + std::to_string(s.vkBinding) + " gl " + std::to_string(s.glIndex) + "\n";
    for (const layout::CombinedPair& p : block.combinedPairs)
        text += "unit " + std::to_string(p.glUnit) + " = " + std::to_string(p.textureSlot) + "/" +
                std::to_string(p.samplerSlot) + "\n";
    for (uint32_t range : block.glRange) text += std::to_string(range) + " ";
    return text;
}

size_t heapInUse() { return mallinfo2().uordblks; }

TEST(SessionCache, BlockLayoutsAreTheSameAfterUnrelatedQueriesAndCompiles) {
    SessionDesc desc;
    desc.searchPaths = {kPaper};
    Session session(desc);
    auto forward = session.loadModuleFromFile(kPaper + "/forward_pass.slang");
    ASSERT_TRUE(forward.ok()) << forward.message();
    auto material = session.findType(*forward.value(), "TexturedLambertian");
    ASSERT_TRUE(material.ok()) << material.message();
    auto before = session.parameterBlockLayout(material.value());
    ASSERT_TRUE(before.ok()) << before.message();
    const std::string described = describe(*before.value());
    EXPECT_NE(described.find("unit "), std::string::npos) << described;  // it has GL texture units

    // Unrelated queries and a compile of another variant.
    auto entry = session.findEntryPoint(*forward.value(), "forwardPass");
    ASSERT_TRUE(entry.ok()) << entry.message();
    auto lights = session.findType(*forward.value(), "LightArray<PointLight, 4>");
    auto point = session.findType(*forward.value(), "PointLight");
    ASSERT_TRUE(lights.ok() && point.ok());
    ProgramRequest request;
    request.entryPoints = {entry.value()};
    request.args = {SpecializationArg::ofType(material.value()), SpecializationArg::ofType(lights.value())};
    auto program = session.compileProgram(request);
    ASSERT_TRUE(program.ok()) << program.message();
    for (int i = 0; i < 5; ++i) ASSERT_TRUE(session.findType(*forward.value(), "LightPair<PointLight, PointLight>").ok());

    auto after = session.parameterBlockLayout(material.value());
    ASSERT_TRUE(after.ok());
    EXPECT_EQ(describe(*after.value()), described);
    EXPECT_EQ(after.value(), before.value());  // not even recomputed
    // The program's own block of that material agrees with the layout fetched on its own.
    bool found = false;
    for (const layout::ProgramBlock& block : program.value()->bindings.blocks)
        if (block.layout.type == material.value().type) {
            EXPECT_EQ(describe(block.layout), described);
            found = true;
        }
    EXPECT_TRUE(found);

    // Compiled again after the queries: the cached program, so the queries did not make it lower again.
    auto again = session.compileProgram(request);
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(again.value(), program.value());
}

TEST(SessionCache, RepeatedIdenticalQueriesDoNotGrowMemory) {
    SessionDesc desc;
    desc.searchPaths = {kPaper};
    Session session(desc);
    auto forward = session.loadModuleFromFile(kPaper + "/forward_pass.slang");
    ASSERT_TRUE(forward.ok()) << forward.message();
    auto entry = session.findEntryPoint(*forward.value(), "forwardPass");
    ASSERT_TRUE(entry.ok());
    auto query = [&] {
        auto material = session.findType(*forward.value(), "TexturedLambertian");
        auto lights = session.findType(*forward.value(), "LightPair<DirectionalLight, LightArray<PointLight, 4>>");
        EXPECT_TRUE(material.ok() && lights.ok());
        EXPECT_TRUE(session.parameterBlockLayout(lights.value()).ok());
        ProgramRequest request;
        request.entryPoints = {entry.value()};
        request.args = {SpecializationArg::ofType(material.value()), SpecializationArg::ofType(lights.value())};
        EXPECT_TRUE(session.compileProgram(request).ok());
        return material.value().type;
    };
    const ast::Type* first = query();  // fills the caches
    const size_t start = heapInUse();
    for (int i = 0; i < 200; ++i) EXPECT_EQ(query(), first);
    // A few hundred bytes of temporaries may stay in the allocator's accounting; 200 new query modules or
    // programs would be hundreds of kilobytes.
    EXPECT_LT(heapInUse(), start + 16 * 1024) << "grew by " << heapInUse() - start << " bytes";
}

}  // namespace
}  // namespace facet::compiler::testing
