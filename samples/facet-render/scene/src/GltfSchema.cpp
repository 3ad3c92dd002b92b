// The schema subset as a small tree of property specifications, checked by one recursive walk.
#include "GltfSchema.h"

#include <deque>
#include <map>
#include <string>
#include <vector>

namespace facet::render {

namespace {

using nlohmann::json;

enum class Kind { Any, Object, Map, Array, String, Number, Bool, UInt };

// One property's expectation. Object: named fields; Map: every member has `element`'s spec (attributes);
// Array: every item has `element`'s spec, with an optional exact length.
struct Spec {
    Kind kind = Kind::Any;
    std::map<std::string, const Spec*> fields;
    std::vector<std::string> required;
    const Spec* element = nullptr;
    size_t exactLength = 0;  // 0 = any length
};

constexpr uint64_t kMaxIndex = (1ull << 31) - 1;  // tinygltf stores indices and counts in int
constexpr uint64_t kMaxBytes = 1ull << 40;        // byte offsets and lengths; far above any file we accept

const char* kindName(Kind kind) {
    switch (kind) {
    case Kind::Object: case Kind::Map: return "an object";
    case Kind::Array: return "an array";
    case Kind::String: return "a string";
    case Kind::Number: return "a number";
    case Kind::Bool: return "a boolean";
    case Kind::UInt: return "an unsigned integer (uint)";
    case Kind::Any: break;
    }
    return "anything";
}

// The spec tree, built once; deque keeps node addresses stable while it grows.
class Schema {
public:
    Schema() { build(); }
    const Spec& root() const { return *m_root; }

private:
    Spec* make(Kind kind) { return &m_nodes.emplace_back(Spec{kind, {}, {}, nullptr, 0}); }
    Spec* arrayOf(const Spec* element, size_t exactLength = 0) {
        Spec* s = make(Kind::Array);
        s->element = element;
        s->exactLength = exactLength;
        return s;
    }
    Spec* object(std::map<std::string, const Spec*> fields, std::vector<std::string> required = {}) {
        Spec* s = make(Kind::Object);
        s->fields = std::move(fields);
        s->required = std::move(required);
        return s;
    }

    void build() {
        const Spec* str = make(Kind::String);
        const Spec* num = make(Kind::Number);
        const Spec* boolean = make(Kind::Bool);
        const Spec* uint = make(Kind::UInt);
        const Spec* any = make(Kind::Any);
        const Spec* uints = arrayOf(uint);
        const Spec* nums = arrayOf(num);
        Spec* attributes = make(Kind::Map);
        attributes->element = uint;

        const Spec* textureInfo = object({{"index", uint}, {"texCoord", uint}, {"extras", any}}, {"index"});
        const Spec* normalInfo = object({{"index", uint}, {"texCoord", uint}, {"scale", num}}, {"index"});
        const Spec* occlusionInfo = object({{"index", uint}, {"texCoord", uint}, {"strength", num}}, {"index"});
        const Spec* pbr = object({{"baseColorFactor", arrayOf(num, 4)}, {"baseColorTexture", textureInfo},
                                  {"metallicFactor", num}, {"roughnessFactor", num},
                                  {"metallicRoughnessTexture", textureInfo}});
        const Spec* material = object({{"name", str}, {"pbrMetallicRoughness", pbr}, {"normalTexture", normalInfo},
                                       {"occlusionTexture", occlusionInfo}, {"emissiveTexture", textureInfo},
                                       {"emissiveFactor", arrayOf(num, 3)}, {"alphaMode", str},
                                       {"alphaCutoff", num}, {"doubleSided", boolean}});
        const Spec* primitive = object({{"attributes", attributes}, {"indices", uint}, {"material", uint},
                                        {"mode", uint}, {"targets", arrayOf(attributes)}},
                                       {"attributes"});
        const Spec* mesh = object({{"name", str}, {"primitives", arrayOf(primitive)}, {"weights", nums}},
                                  {"primitives"});
        const Spec* node = object({{"name", str}, {"camera", uint}, {"children", uints}, {"skin", uint},
                                   {"matrix", arrayOf(num, 16)}, {"mesh", uint}, {"rotation", arrayOf(num, 4)},
                                   {"scale", arrayOf(num, 3)}, {"translation", arrayOf(num, 3)},
                                   {"weights", nums}});
        const Spec* sparseIndices = object({{"bufferView", uint}, {"byteOffset", uint}, {"componentType", uint}},
                                           {"bufferView", "componentType"});
        const Spec* sparseValues = object({{"bufferView", uint}, {"byteOffset", uint}}, {"bufferView"});
        const Spec* sparse = object({{"count", uint}, {"indices", sparseIndices}, {"values", sparseValues}},
                                    {"count", "indices", "values"});
        const Spec* accessor = object({{"name", str}, {"bufferView", uint}, {"byteOffset", uint},
                                       {"componentType", uint}, {"normalized", boolean}, {"count", uint},
                                       {"type", str}, {"max", nums}, {"min", nums}, {"sparse", sparse}},
                                      {"componentType", "count", "type"});
        const Spec* bufferView = object({{"name", str}, {"buffer", uint}, {"byteOffset", uint},
                                         {"byteLength", uint}, {"byteStride", uint}, {"target", uint}},
                                        {"buffer", "byteLength"});
        const Spec* buffer = object({{"name", str}, {"uri", str}, {"byteLength", uint}}, {"byteLength"});
        const Spec* image = object({{"name", str}, {"uri", str}, {"mimeType", str}, {"bufferView", uint}});
        const Spec* texture = object({{"name", str}, {"sampler", uint}, {"source", uint}});
        const Spec* sampler = object({{"name", str}, {"magFilter", uint}, {"minFilter", uint}, {"wrapS", uint},
                                      {"wrapT", uint}});
        const Spec* perspective = object({{"aspectRatio", num}, {"yfov", num}, {"zfar", num}, {"znear", num}},
                                         {"yfov", "znear"});
        const Spec* orthographic = object({{"xmag", num}, {"ymag", num}, {"zfar", num}, {"znear", num}},
                                          {"xmag", "ymag", "zfar", "znear"});
        const Spec* camera = object({{"name", str}, {"type", str}, {"perspective", perspective},
                                     {"orthographic", orthographic}},
                                    {"type"});
        const Spec* scene = object({{"name", str}, {"nodes", uints}});
        const Spec* asset = object({{"version", str}, {"minVersion", str}, {"generator", str}, {"copyright", str}},
                                   {"version"});
        const Spec* objects = arrayOf(make(Kind::Object));  // skins, animations: only their shape is checked
        m_root = object({{"asset", asset}, {"scene", uint}, {"scenes", arrayOf(scene)}, {"nodes", arrayOf(node)},
                         {"meshes", arrayOf(mesh)}, {"accessors", arrayOf(accessor)},
                         {"bufferViews", arrayOf(bufferView)}, {"buffers", arrayOf(buffer)},
                         {"materials", arrayOf(material)}, {"textures", arrayOf(texture)},
                         {"images", arrayOf(image)}, {"samplers", arrayOf(sampler)},
                         {"cameras", arrayOf(camera)}, {"skins", objects}, {"animations", objects},
                         {"extensionsUsed", arrayOf(str)}, {"extensionsRequired", arrayOf(str)}},
                        {"asset"});
        // KHR_lights_punctual: the root's light list and the nodes' references.
        const Spec* spot = object({{"innerConeAngle", num}, {"outerConeAngle", num}});
        const Spec* light = object({{"name", str}, {"type", str}, {"color", arrayOf(num, 3)}, {"intensity", num},
                                    {"range", num}, {"spot", spot}},
                                   {"type"});
        m_rootLights = object({{"lights", arrayOf(light)}});
        m_nodeLight = object({{"light", uint}}, {"light"});
        m_textureTransform =
            object({{"offset", arrayOf(num, 2)}, {"rotation", num}, {"scale", arrayOf(num, 2)}, {"texCoord", uint}});
    }

    std::deque<Spec> m_nodes;
    const Spec* m_root = nullptr;

public:
    const Spec* m_rootLights = nullptr;  ///< KHR_lights_punctual at the root
    const Spec* m_nodeLight = nullptr;   ///< KHR_lights_punctual on a node
    const Spec* m_textureTransform = nullptr;  ///< KHR_texture_transform on a texture reference
};

const Schema& schema() {
    static const Schema instance;
    return instance;
}

std::string mismatch(const std::string& path, Kind expected, const json& value) {
    return "'" + path + "' must be " + kindName(expected) + " (got " + value.type_name() + ")";
}

Status check(const json& value, const Spec& spec, const std::string& path);

// Every "extensions" member holds objects (one per extension); the three the loader reads are checked fully.
Status checkExtensions(const json& value, const std::string& path, bool atRoot, bool atNode) {
    if (!value.is_object()) return makeError(mismatch(path, Kind::Object, value));
    for (auto it = value.begin(); it != value.end(); ++it) {
        std::string member = path + "." + it.key();
        if (!it.value().is_object()) return makeError(mismatch(member, Kind::Object, it.value()));
        if (it.key() == "KHR_lights_punctual" && (atRoot || atNode))
            FACET_TRY(check(it.value(), atRoot ? *schema().m_rootLights : *schema().m_nodeLight, member));
        if (it.key() == "KHR_texture_transform") FACET_TRY(check(it.value(), *schema().m_textureTransform, member));
    }
    return Status::success();
}

Status checkScalar(const json& value, const Spec& spec, const std::string& path) {
    switch (spec.kind) {
    case Kind::String:
        if (!value.is_string()) return makeError(mismatch(path, spec.kind, value));
        break;
    case Kind::Number:
        if (!value.is_number()) return makeError(mismatch(path, spec.kind, value));
        break;
    case Kind::Bool:
        if (!value.is_boolean()) return makeError(mismatch(path, spec.kind, value));
        break;
    case Kind::UInt: {
        if (!value.is_number_unsigned()) {
            // nlohmann stores non-negative integers as unsigned, so anything else is negative or fractional.
            return makeError(mismatch(path, spec.kind, value) +
                             (value.is_number() ? ": the value is negative or not whole" : ""));
        }
        bool bytes = path.size() >= 4 && (path.ends_with("byteOffset") || path.ends_with("byteLength"));
        uint64_t limit = bytes ? kMaxBytes : kMaxIndex;
        if (value.get<uint64_t>() > limit)
            return makeError("'" + path + "' is " + std::to_string(value.get<uint64_t>()) +
                             ", more than the largest supported value " + std::to_string(limit));
        break;
    }
    default: break;
    }
    return Status::success();
}

Status check(const json& value, const Spec& spec, const std::string& path) {
    switch (spec.kind) {
    case Kind::Any: return Status::success();
    case Kind::Array: {
        if (!value.is_array()) return makeError(mismatch(path, spec.kind, value));
        if (spec.exactLength && value.size() != spec.exactLength)
            return makeError("'" + path + "' must have " + std::to_string(spec.exactLength) + " elements (has " +
                             std::to_string(value.size()) + ")");
        for (size_t i = 0; i < value.size(); ++i)
            FACET_TRY(check(value[i], *spec.element, path + "[" + std::to_string(i) + "]"));
        return Status::success();
    }
    case Kind::Map: {
        if (!value.is_object()) return makeError(mismatch(path, spec.kind, value));
        for (auto it = value.begin(); it != value.end(); ++it)
            FACET_TRY(check(it.value(), *spec.element, path + "." + it.key()));
        return Status::success();
    }
    case Kind::Object: {
        if (!value.is_object()) return makeError(mismatch(path, spec.kind, value));
        // Present members first: a wrongly typed member is the more useful message when both are wrong.
        for (auto it = value.begin(); it != value.end(); ++it) {
            std::string member = path.empty() ? it.key() : path + "." + it.key();
            if (it.key() == "extensions") {
                bool atNode = path.starts_with("nodes[") && path.find('.') == std::string::npos;
                FACET_TRY(checkExtensions(it.value(), member, path.empty(), atNode));
                continue;
            }
            auto field = spec.fields.find(it.key());
            if (field != spec.fields.end()) FACET_TRY(check(it.value(), *field->second, member));
        }
        for (const std::string& name : spec.required)
            if (!value.contains(name))
                return makeError((path.empty() ? std::string("the top-level object") : "'" + path + "'") +
                                 " is missing its required '" + name + "'");
        return Status::success();
    }
    default: return checkScalar(value, spec, path);
    }
}

uint64_t uintOr(const json& object, const char* name, uint64_t fallback) {
    auto it = object.find(name);
    return it != object.end() && it->is_number_unsigned() ? it->get<uint64_t>() : fallback;
}

}  // namespace

Status checkGltfSchema(const nlohmann::json& root) {
    if (!root.is_object()) return makeError(std::string("the glTF JSON must be an object (got ") + root.type_name() + ")");
    return check(root, schema().root(), "");
}

Status checkImageBufferViews(const nlohmann::json& root) {
    auto images = root.find("images");
    if (images == root.end()) return Status::success();
    const json empty = json::array();
    const json& views = root.contains("bufferViews") ? root["bufferViews"] : empty;
    const json& buffers = root.contains("buffers") ? root["buffers"] : empty;
    for (size_t i = 0; i < images->size(); ++i) {
        const json& image = (*images)[i];
        if (!image.contains("bufferView")) continue;
        std::string where = " (image " + std::to_string(i) + ")";
        uint64_t view = image["bufferView"].get<uint64_t>();
        if (view >= views.size())
            return makeError("bufferView " + std::to_string(view) + " does not exist" + where);
        uint64_t buffer = uintOr(views[view], "buffer", ~0ull);
        if (buffer >= buffers.size())
            return makeError("bufferView " + std::to_string(view) + " names buffer " + std::to_string(buffer) +
                             ", which does not exist" + where);
        uint64_t offset = uintOr(views[view], "byteOffset", 0), length = uintOr(views[view], "byteLength", 0);
        uint64_t bufferLength = uintOr(buffers[buffer], "byteLength", 0);
        if (length == 0 || offset + length > bufferLength)
            return makeError("bufferView " + std::to_string(view) + " bytes [" + std::to_string(offset) + ", " +
                             std::to_string(offset + length) + ") lie outside buffer " + std::to_string(buffer) +
                             " (" + std::to_string(bufferLength) + " bytes)" + where);
    }
    return Status::success();
}

}  // namespace facet::render
