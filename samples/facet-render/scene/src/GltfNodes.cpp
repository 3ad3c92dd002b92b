// Node traversal. Each node is visited at most once: glTF requires the node hierarchy of a scene to be a set
// of disjoint trees, and checking that is also what makes cycles (RecursiveNodes) terminate.
#include "GltfNodes.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace facet::render {

namespace {

bool finiteMatrix(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

glm::mat4 localTransform(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) {
        glm::mat4 m;
        for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = float(node.matrix[size_t(i)]);  // column-major, as glTF
        return m;
    }
    glm::mat4 m(1.0f);
    if (node.translation.size() == 3)
        m = glm::translate(m, glm::vec3(float(node.translation[0]), float(node.translation[1]), float(node.translation[2])));
    if (node.rotation.size() == 4) {
        glm::quat q(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]), float(node.rotation[2]));
        float len = glm::length(q);
        if (len > 1e-12f) m *= glm::mat4_cast(q / len);
    }
    if (node.scale.size() == 3) m = glm::scale(m, glm::vec3(float(node.scale[0]), float(node.scale[1]), float(node.scale[2])));
    return m;
}

// An orthonormal frame from a world matrix (scale and skew removed), so views stay rigid.
glm::mat4 rigidFrame(const glm::mat4& world) {
    glm::vec3 z = glm::vec3(world[2]), y = glm::vec3(world[1]);
    z = glm::length(z) > 1e-12f ? glm::normalize(z) : glm::vec3(0, 0, 1);
    glm::vec3 x = glm::cross(y, z);
    if (glm::length(x) < 1e-12f) x = glm::abs(z.y) < 0.9f ? glm::cross(glm::vec3(0, 1, 0), z) : glm::cross(glm::vec3(1, 0, 0), z);
    x = glm::normalize(x);
    y = glm::cross(z, x);
    return glm::mat4(glm::vec4(x, 0), glm::vec4(y, 0), glm::vec4(z, 0), world[3]);
}

class NodeWalker {
public:
    NodeWalker(const tinygltf::Model& model, const MeshPrimitiveMap& meshes, Scene& scene)
        : m_model(model), m_meshes(meshes), m_scene(scene), m_state(model.nodes.size(), 0) {}

    Status walk() {
        std::vector<int> roots;
        if (!m_model.scenes.empty()) {
            int sceneIndex = m_model.defaultScene >= 0 ? m_model.defaultScene : 0;
            if (size_t(sceneIndex) >= m_model.scenes.size())
                return makeError("the default scene " + std::to_string(sceneIndex) + " does not exist (" +
                                 std::to_string(m_model.scenes.size()) + " scenes)");
            roots = m_model.scenes[size_t(sceneIndex)].nodes;
            m_where = "scene " + std::to_string(sceneIndex);
        } else {
            // No scene: every node that is nobody's child is a root.
            std::vector<uint8_t> isChild(m_model.nodes.size(), 0);
            for (size_t n = 0; n < m_model.nodes.size(); ++n)
                for (int c : m_model.nodes[n].children)
                    if (c >= 0 && size_t(c) < isChild.size()) isChild[size_t(c)] = 1;
            for (size_t n = 0; n < m_model.nodes.size(); ++n)
                if (!isChild[n]) roots.push_back(int(n));
            if (roots.empty() && !m_model.nodes.empty())
                return makeError("no scene and no root node: every node is some node's child (a node cycle)");
            if (!m_model.nodes.empty()) m_scene.warnings.push_back("no scene: drawing every root node");
            m_where = "root nodes";
        }
        for (int root : roots) FACET_TRY(visit(root, glm::mat4(1.0f), 0));
        return Status::success();
    }

private:
    Status visit(int index, const glm::mat4& parent, int depth) {
        if (index < 0 || size_t(index) >= m_model.nodes.size())
            return makeError("node " + std::to_string(index) + " does not exist (" + std::to_string(m_model.nodes.size()) +
                             " nodes; " + m_where + ")");
        if (m_state[size_t(index)] == 1) return makeError("node cycle: node " + std::to_string(index) + " is its own ancestor (" + pathText() + ")");
        if (m_state[size_t(index)] == 2)
            return makeError("node " + std::to_string(index) + " has two parents; glTF nodes must form trees (" + pathText() + ")");
        if (depth >= kMaxNodeDepth) return makeError("the node tree is deeper than " + std::to_string(kMaxNodeDepth) + " (" + pathText() + ")");
        m_state[size_t(index)] = 1;
        m_path.push_back(index);
        const tinygltf::Node& node = m_model.nodes[size_t(index)];
        glm::mat4 world = parent * localTransform(node);
        if (!finiteMatrix(world)) return makeError("the world transform is not finite (" + pathText() + ")");

        if (node.mesh >= 0) {
            if (size_t(node.mesh) >= m_meshes.size())
                return makeError("mesh " + std::to_string(node.mesh) + " does not exist (" + pathText() + ")");
            glm::mat4 normal = normalMatrixOf(world);
            for (int32_t prim : m_meshes[size_t(node.mesh)])
                if (prim >= 0) m_scene.draws.push_back({uint32_t(prim), world, normal});
        }
        if (node.camera >= 0) FACET_TRY(addCamera(node.camera, world));
        auto light = node.extensions.find("KHR_lights_punctual");
        if (light != node.extensions.end() && light->second.Has("light"))
            FACET_TRY(addLight(light->second.Get("light").GetNumberAsInt(), world));
        for (int child : node.children) FACET_TRY(visit(child, world, depth + 1));
        m_path.pop_back();
        m_state[size_t(index)] = 2;
        return Status::success();
    }

    std::string pathText() const {
        std::string text = m_where + ", node path";
        for (int n : m_path) text += " " + std::to_string(n);
        return text;
    }

    Status addCamera(int index, const glm::mat4& world) {
        if (size_t(index) >= m_model.cameras.size())
            return makeError("camera " + std::to_string(index) + " does not exist (" + pathText() + ")");
        const tinygltf::Camera& src = m_model.cameras[size_t(index)];
        Camera cam;
        cam.name = src.name.empty() ? "camera " + std::to_string(index) : src.name;
        glm::mat4 frame = rigidFrame(world);
        cam.position = glm::vec3(frame[3]);
        cam.view = glm::inverse(frame);
        if (src.type == "perspective") {
            cam.perspective = true;
            cam.yfov = float(src.perspective.yfov);
            cam.aspectRatio = float(src.perspective.aspectRatio);
            cam.znear = float(src.perspective.znear);
            cam.zfar = float(src.perspective.zfar);
            if (!(cam.yfov > 0.0f && cam.yfov < 3.14159f) || !(cam.znear > 0.0f) || cam.aspectRatio < 0.0f ||
                (cam.zfar != 0.0f && !(cam.zfar > cam.znear)))
                return makeError("camera '" + cam.name + "' has an invalid perspective (yfov " + std::to_string(cam.yfov) +
                                 ", znear " + std::to_string(cam.znear) + ", zfar " + std::to_string(cam.zfar) + ")");
        } else if (src.type == "orthographic") {
            cam.perspective = false;
            cam.xmag = float(src.orthographic.xmag);
            cam.ymag = float(src.orthographic.ymag);
            cam.znear = float(src.orthographic.znear);
            cam.zfar = float(src.orthographic.zfar);
            if (cam.xmag == 0.0f || cam.ymag == 0.0f || !(cam.zfar > cam.znear) || cam.znear < 0.0f)
                return makeError("camera '" + cam.name + "' has an invalid orthographic projection");
        } else {
            m_scene.warnings.push_back("camera '" + cam.name + "' has unknown type '" + src.type + "'; skipped");
            return Status::success();
        }
        m_scene.cameras.push_back(cam);
        return Status::success();
    }

    Status addLight(int index, const glm::mat4& world) {
        if (index < 0 || size_t(index) >= m_model.lights.size())
            return makeError("KHR_lights_punctual light " + std::to_string(index) + " does not exist (" + pathText() + ")");
        const tinygltf::Light& src = m_model.lights[size_t(index)];
        Light light;
        if (src.type == "directional") light.type = Light::Type::Directional;
        else if (src.type == "point") light.type = Light::Type::Point;
        else if (src.type == "spot") light.type = Light::Type::Spot;
        else {
            m_scene.warnings.push_back("light " + std::to_string(index) + " has unknown type '" + src.type + "'; skipped");
            return Status::success();
        }
        if (src.color.size() == 3) light.color = glm::vec3(float(src.color[0]), float(src.color[1]), float(src.color[2]));
        light.intensity = float(src.intensity);
        light.range = float(src.range);
        light.innerConeAngle = float(src.spot.innerConeAngle);
        light.outerConeAngle = float(src.spot.outerConeAngle);
        light.position = glm::vec3(world[3]);
        glm::vec3 dir = glm::mat3(world) * glm::vec3(0, 0, -1);
        light.direction = glm::length(dir) > 1e-12f ? glm::normalize(dir) : glm::vec3(0, 0, -1);
        if (light.range < 0.0f || light.intensity < 0.0f || light.outerConeAngle < light.innerConeAngle)
            return makeError("light " + std::to_string(index) + " has a negative range or intensity, or inner cone > outer cone");
        m_scene.lights.push_back(light);
        return Status::success();
    }

    const tinygltf::Model& m_model;
    const MeshPrimitiveMap& m_meshes;
    Scene& m_scene;
    std::vector<uint8_t> m_state;  // 0 unvisited, 1 on the current path, 2 done
    std::vector<int> m_path;
    std::string m_where;
};

}  // namespace

Status placeNodes(const tinygltf::Model& model, const MeshPrimitiveMap& meshes, Scene& scene) {
    return NodeWalker(model, meshes, scene).walk();
}

}  // namespace facet::render
