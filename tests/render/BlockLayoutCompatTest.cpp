// Block layout compatibility across backends: the blocks the renderer binds (camera, draw transform, every
// material kind, a composed light environment) have the same uniform layout, field by field, whether the
// program is compiled for Vulkan (SPIR-V) or for OpenGL, so a block filled once by path means the same bytes on
// both. (tests/layout-driver's shaderlib-* shapes check the same types against the GL drivers' own answers and
// the SPIR-V Offset decorations.)
#include <gtest/gtest.h>

#include "facet/compiler/Session.h"
#include "facet/render/LightEnvironment.h"
#include "facet/render/BuiltInScene.h"
#include "facet/shaderlib/ShaderLibrary.h"

namespace facet::test {
namespace {

namespace fc = compiler;

std::string describe(const fc::layout::BlockBindingLayout& block) {
    std::string out = block.name + " size " + std::to_string(block.uniformSize) + "\n";
    for (const fc::layout::UniformField& f : block.uniformFields)
        out += "  " + f.path + " @" + std::to_string(f.offset) + " size " + std::to_string(f.size) + " stride " +
               std::to_string(f.arrayStride) + "/" + std::to_string(f.matrixStride) + "\n";
    for (const fc::layout::SlotLayout& s : block.slots)
        out += "  slot " + s.name + " " + fc::layout::slotKindName(s.kind) + " x" + std::to_string(s.count) + "\n";
    return out;
}

/// The program bindings of forwardVertex + forwardFragment<material, lights> for one target.
std::vector<std::string> blocksOf(fc::Target target, const std::string& material, const std::string& lights) {
    fc::SessionDesc desc;
    desc.searchPaths = shaderlib::shaderLibrarySearchPaths();
    fc::Session session(desc);
    auto forward = session.loadModule("forward");
    EXPECT_TRUE(forward.ok()) << forward.message();
    if (!forward.ok()) return {};
    auto vertex = session.findEntryPoint(*forward.value(), "forwardVertex");
    auto fragment = session.findEntryPoint(*forward.value(), "forwardFragment");
    // The scene's types named in one scope, quad lights included (as the renderer does).
    auto scope = session.loadModuleFromSource("compat-scope.slang", "import forward;\nimport quad_light;\n");
    EXPECT_TRUE(scope.ok()) << scope.message();
    if (!scope.ok()) return {};
    auto m = session.findType(*scope.value(), material);
    auto l = session.findType(*scope.value(), lights);
    EXPECT_TRUE(vertex.ok() && fragment.ok() && m.ok() && l.ok()) << m.message() << l.message();
    if (!vertex.ok() || !fragment.ok() || !m.ok() || !l.ok()) return {};
    fc::ProgramRequest request;
    request.entryPoints = {vertex.value(), fragment.value()};
    request.args = {fc::SpecializationArg::ofType(m.value()), fc::SpecializationArg::ofType(l.value())};
    request.target = target;
    auto program = session.compileProgram(request);
    EXPECT_TRUE(program.ok()) << program.message();
    if (!program.ok()) return {};
    std::vector<std::string> blocks;
    for (const fc::layout::ProgramBlock& b : program.value()->bindings.blocks) blocks.push_back(describe(b.layout));
    return blocks;
}

TEST(BlockLayoutCompat, SameUniformLayoutForVulkanAndOpenGl) {
    const std::string lights = render::composeLightEnvironment(render::builtInScene({16, 1})).typeExpression;
    for (const std::string& material : {shaderlib::standardMaterialType(31), shaderlib::standardMaterialType(0),
                                       std::string("TexturedLambertian"), std::string("LambertianMaterial"),
                                       std::string("GlossyMaterial")}) {
        SCOPED_TRACE(material);
        std::vector<std::string> vulkan = blocksOf(fc::Target::Spirv, material, lights);
        std::vector<std::string> gl = blocksOf(fc::Target::GlslOpenGL, material, lights);
        ASSERT_EQ(vulkan.size(), 4u) << "camera, draw transform, material, lights";
        EXPECT_EQ(vulkan, gl);
    }
}

}  // namespace
}  // namespace facet::test
