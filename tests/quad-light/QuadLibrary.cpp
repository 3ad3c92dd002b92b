#include "QuadLibrary.h"

namespace facet::test {

namespace fc = compiler;

fc::SessionDesc librarySessionDesc() {
    const std::string root = std::string(FACET_SOURCE_DIR) + "/shaderlib/";
    fc::SessionDesc desc;
    desc.searchPaths = {root + "brdf", root + "materials", root + "lights", root + "scene", root + "designs"};
    return desc;
}

Result<const fc::CompiledProgram*> compileForward(fc::Session& session, bool withQuadLight, const std::string& lights,
                                                  fc::Target target, const std::string& materialType) {
    // The scene's types module: what a renderer would generate to name its variant's types.
    std::string name = withQuadLight ? "quad_scene_types.slang" : "plain_scene_types.slang";
    std::string text =
        "import forward;\nimport light_composites;\nimport standard_material;\nimport glossy_material;\n"
        "import lambertian_material;\nimport textured_lambertian;\n";
    if (withQuadLight) text += "import quad_light;\n";
    auto scene = session.loadModuleFromSource(name, text);
    if (!scene.ok()) return scene.error();
    auto forward = session.loadModule("forward");
    if (!forward.ok()) return forward.error();
    auto vertex = session.findEntryPoint(*forward.value(), "forwardVertex");
    if (!vertex.ok()) return vertex.error();
    auto fragment = session.findEntryPoint(*forward.value(), "forwardFragment");
    if (!fragment.ok()) return fragment.error();
    auto material = session.findType(*scene.value(), materialType);
    if (!material.ok()) return material.error();
    auto environment = session.findType(*scene.value(), lights);
    if (!environment.ok()) return environment.error();
    fc::ProgramRequest request;
    request.entryPoints = {vertex.value(), fragment.value()};
    request.args = {fc::SpecializationArg::ofType(material.value()), fc::SpecializationArg::ofType(environment.value())};
    request.target = target;
    return session.compileProgram(request);
}

}  // namespace facet::test
