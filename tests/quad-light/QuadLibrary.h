#pragma once
// The shader library as the quad-light tests load it: its search paths, and the forward pass specialized
// with a light environment type from a small in-memory module that imports what the types need (quad_light
// among them or not), since forward itself does not import quad_light.
#include <string>

#include "facet/compiler/Session.h"

namespace facet::test {

/// The light environment with a quad light the tests compile (the example).
constexpr const char* kQuadLights = "LightPair<QuadLight, PointLight>";
/// A light environment without quad lights.
constexpr const char* kPlainLights = "LightPair<DirectionalLight, PointLight>";
/// The material every variant uses: the glTF standard material with every feature.
constexpr const char* kMaterial = "StandardMaterialT<31>";

/// Search paths of the library's modules (shaderlib/brdf, materials, lights, scene, designs).
compiler::SessionDesc librarySessionDesc();

/// forwardVertex + forwardFragment<material, lights> for the target. The types are resolved in an
/// in-memory module importing forward, light_composites, the materials and, if `withQuadLight`,
/// quad_light (loaded once per session).
Result<const compiler::CompiledProgram*> compileForward(compiler::Session& session, bool withQuadLight,
                                                        const std::string& lights, compiler::Target target,
                                                        const std::string& material = kMaterial);

}  // namespace facet::test
