// Mesh primitive conversion.
#include "GltfMeshes.h"

#include <cmath>

#include "GltfAccessors.h"
#include "GltfMaterials.h"
#include "MeshUtil.h"

namespace facet::render {

namespace {

const AccessorRule kPositionRule{{TINYGLTF_TYPE_VEC3}, {TINYGLTF_COMPONENT_TYPE_FLOAT}};
const AccessorRule kNormalRule{{TINYGLTF_TYPE_VEC3}, {TINYGLTF_COMPONENT_TYPE_FLOAT}};
const AccessorRule kTangentRule{{TINYGLTF_TYPE_VEC4}, {TINYGLTF_COMPONENT_TYPE_FLOAT}};
const AccessorRule kTexcoordRule{{TINYGLTF_TYPE_VEC2},
                                 {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                  TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT}};

class MeshConverter {
public:
    MeshConverter(const tinygltf::Model& model, Scene& scene) : m_model(model), m_scene(scene) {}

    Result<MeshPrimitiveMap> convert() {
        MeshPrimitiveMap map(m_model.meshes.size());
        for (size_t m = 0; m < m_model.meshes.size(); ++m) {
            const tinygltf::Mesh& mesh = m_model.meshes[m];
            for (size_t p = 0; p < mesh.primitives.size(); ++p) {
                m_where = (mesh.name.empty() ? "mesh " + std::to_string(m) : "mesh '" + mesh.name + "'") + " primitive " + std::to_string(p);
                auto index = convertPrimitive(mesh.primitives[p]);
                if (!index.ok()) return makeError(index.error().message + " (" + m_where + ")");
                map[m].push_back(*index);
            }
        }
        return map;
    }

private:
    void warn(const std::string& message) { m_scene.warnings.push_back(message + " (" + m_where + ")"); }

    // Reads one attribute; an error names it, and its count must match POSITION's.
    Result<FloatArray> attribute(const tinygltf::Primitive& prim, const std::string& name, const AccessorRule& rule,
                                 size_t expectedCount) {
        auto values = readFloatAccessor(m_model, prim.attributes.at(name), rule);
        if (!values.ok()) return makeError(values.error().message + " (attribute " + name + ")");
        if (expectedCount != SIZE_MAX && values->count != expectedCount)
            return makeError("attribute " + name + " has " + std::to_string(values->count) + " elements, POSITION has " +
                             std::to_string(expectedCount));
        return values;
    }

    // Turns strips and fans into lists; checks the list length.
    Result<std::vector<uint32_t>> triangleList(std::vector<uint32_t> indices, int mode) {
        std::vector<uint32_t> list;
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            if (indices.size() % 3 != 0)
                return makeError("TRIANGLES needs a multiple of 3 " + std::string(m_indexed ? "indices" : "vertices") +
                                 ", has " + std::to_string(indices.size()));
            return indices;
        }
        for (size_t i = 2; i < indices.size(); ++i) {
            if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
                // Every other triangle swaps its first two vertices to keep the winding (spec, mesh section).
                bool even = (i % 2) == 0;
                list.insert(list.end(), {indices[even ? i - 2 : i - 1], indices[even ? i - 1 : i - 2], indices[i]});
            } else {
                list.insert(list.end(), {indices[i - 1], indices[i], indices[0]});
            }
        }
        if (indices.size() < 3) return makeError("a strip or fan needs at least 3 vertices, has " + std::to_string(indices.size()));
        return list;
    }

    Result<int32_t> convertPrimitive(const tinygltf::Primitive& prim) {
        int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
        if (mode > TINYGLTF_MODE_TRIANGLE_FAN) return makeError("mode " + std::to_string(mode) + " is not a glTF primitive mode");
        if (mode < TINYGLTF_MODE_TRIANGLES) {
            warn(std::string(mode == TINYGLTF_MODE_POINTS ? "points" : "lines") + " skipped (only triangles are drawn)");
            return int32_t(-1);
        }
        if (!prim.attributes.count("POSITION")) {
            warn("no POSITION attribute; skipped");
            return int32_t(-1);
        }
        auto positions = attribute(prim, "POSITION", kPositionRule, SIZE_MAX);
        FACET_TRY(positions);
        size_t count = positions->count;
        bool hasNormals = prim.attributes.count("NORMAL") != 0, hasTangents = prim.attributes.count("TANGENT") != 0;
        bool hasUvs = prim.attributes.count("TEXCOORD_0") != 0;
        FloatArray normals, tangents, uvs;
        if (hasNormals) { auto r = attribute(prim, "NORMAL", kNormalRule, count); FACET_TRY(r); normals = std::move(*r); }
        if (hasTangents) { auto r = attribute(prim, "TANGENT", kTangentRule, count); FACET_TRY(r); tangents = std::move(*r); }
        if (hasUvs) { auto r = attribute(prim, "TEXCOORD_0", kTexcoordRule, count); FACET_TRY(r); uvs = std::move(*r); }
        if (!prim.targets.empty()) warn("morph targets ignored (base shape drawn)");

        std::vector<uint32_t> indices;
        m_indexed = prim.indices >= 0;
        if (m_indexed) {
            auto read = readIndexAccessor(m_model, prim.indices);
            if (!read.ok()) return makeError(read.error().message + " (indices)");
            indices = std::move(*read);
            for (size_t i = 0; i < indices.size(); ++i)
                if (indices[i] >= count)
                    return makeError("index " + std::to_string(indices[i]) + " at position " + std::to_string(i) +
                                     " is out of range: the primitive has " + std::to_string(count) + " vertices (indices)");
        } else {
            indices.resize(count);
            for (size_t i = 0; i < count; ++i) indices[i] = uint32_t(i);
        }
        auto list = triangleList(std::move(indices), mode);
        FACET_TRY(list);
        if (list->empty()) {
            warn("no triangles; skipped");
            return int32_t(-1);
        }
        m_vertexTotal += count;
        m_indexTotal += list->size();
        if (m_vertexTotal > kMaxSceneVertices || m_indexTotal > 3 * kMaxSceneVertices)
            return makeError("the scene needs more than " + std::to_string(kMaxSceneVertices) + " vertices");

        Primitive out;
        out.vertices.resize(count);
        for (size_t i = 0; i < count; ++i) {
            Vertex& v = out.vertices[i];
            v.position = glm::vec3(positions->values[i * 3], positions->values[i * 3 + 1], positions->values[i * 3 + 2]);
            if (!std::isfinite(v.position.x) || !std::isfinite(v.position.y) || !std::isfinite(v.position.z))
                return makeError("POSITION " + std::to_string(i) + " is not finite (attribute POSITION)");
            v.normal = hasNormals ? glm::vec3(normals.values[i * 3], normals.values[i * 3 + 1], normals.values[i * 3 + 2]) : glm::vec3(0.0f);
            v.uv = hasUvs ? glm::vec2(uvs.values[i * 2], uvs.values[i * 2 + 1]) : glm::vec2(0.0f);
            if (!std::isfinite(v.uv.x) || !std::isfinite(v.uv.y)) v.uv = glm::vec2(0.0f);
            v.tangent = hasTangents ? glm::vec4(tangents.values[i * 4], tangents.values[i * 4 + 1], tangents.values[i * 4 + 2], tangents.values[i * 4 + 3]) : glm::vec4(0.0f);
        }
        out.indices = std::move(*list);
        if (!hasNormals) computeFlatNormals(out);
        if (hasTangents && hasNormals) {
            for (Vertex& v : out.vertices) orthonormalizeVertex(v);
        } else {
            computeTangents(out);  // flat normals unshare vertices, so given tangents would no longer line up
        }

        if (prim.material >= 0) {
            if (size_t(prim.material) >= m_model.materials.size())
                return makeError("material " + std::to_string(prim.material) + " does not exist");
            out.material = prim.material;  // materials are converted first, in file order
        } else {
            if (m_defaultMaterial < 0) m_defaultMaterial = appendDefaultMaterial(m_scene);
            out.material = m_defaultMaterial;
        }
        m_scene.primitives.push_back(std::move(out));
        return int32_t(m_scene.primitives.size() - 1);
    }

    const tinygltf::Model& m_model;
    Scene& m_scene;
    std::string m_where;
    bool m_indexed = false;
    int32_t m_defaultMaterial = -1;
    size_t m_vertexTotal = 0, m_indexTotal = 0;
};

}  // namespace

Result<MeshPrimitiveMap> convertMeshes(const tinygltf::Model& model, Scene& scene) {
    return MeshConverter(model, scene).convert();
}

}  // namespace facet::render
