#pragma once
// glTF 2.0 loading (.gltf with external or data-URI buffers, .glb) into the Scene model, with every index,
// byte range, component type and count validated before it is read: a malformed file yields an Error naming
// the file and the offending object, never a crash.
#include <string>

#include "facet/common/Result.h"
#include "facet/render/Scene.h"

namespace facet::render {

/// Loads a .gltf or .glb file. Errors read "FILE: error: what (mesh 'x' primitive 0 attribute NORMAL)".
/// Recoverable problems (a missing image, an ignored extension, points/lines) become Scene::warnings.
Result<Scene> loadGltfScene(const std::string& path);

/// Appends default lights sized to the scene's bounds: a sun, an ambient term and one point light. Meant for
/// files that bring no lights of their own.
void addDefaultLights(Scene& scene);

/// A perspective camera that frames the scene's bounds from a 3/4 view (above, front right).
Camera defaultCamera(const Scene& scene);

}  // namespace facet::render
