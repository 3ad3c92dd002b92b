// The light environment type of a scene, composed from the kinds it has: a string for Session::findType and
// the field paths of each kind's lights in that type's block.
#include "facet/shaderlib/ShaderLibrary.h"

namespace facet::shaderlib {

const char* lightKindTypeName(LightKind kind) {
    switch (kind) {
        case LightKind::Directional: return "DirectionalLight";
        case LightKind::Point: return "PointLight";
        case LightKind::Spot: return "SpotLight";
        case LightKind::Quad: return "QuadLight";
        case LightKind::Ambient: return "AmbientLight";
    }
    return "?";
}

namespace {

std::string join(const std::string& path, const std::string& field) { return path.empty() ? field : path + "." + field; }

}  // namespace

std::string LightEnvironmentPart::lightPath(uint32_t i) const {
    return isArray ? join(path, "lights[" + std::to_string(i) + "]") : path;
}

std::string LightEnvironmentPart::countPath() const { return join(path, "count"); }

std::vector<LightEnvironmentPart> lightEnvironmentParts(const LightCounts& counts) {
    std::vector<LightEnvironmentPart> parts;
    auto add = [&](LightKind kind, uint32_t count) {
        if (count == 0) return;
        LightEnvironmentPart part;
        part.kind = kind;
        part.count = count;
        part.isArray = count > 1;
        part.type = part.isArray ? "LightArray<" + std::string(lightKindTypeName(kind)) + ", " + std::to_string(count) + ">"
                                 : std::string(lightKindTypeName(kind));
        parts.push_back(part);
    };
    add(LightKind::Directional, counts.directional);
    add(LightKind::Point, counts.point);
    add(LightKind::Spot, counts.spot);
    add(LightKind::Quad, counts.quad);
    add(LightKind::Ambient, counts.ambient ? 1 : 0);
    // Right-nested pairs: part i is at tail.tail...(i times).head, the last one at tail...(n-1 times).
    std::string prefix;
    for (size_t i = 0; i < parts.size(); ++i) {
        const bool last = i + 1 == parts.size();
        parts[i].path = last ? prefix : join(prefix, "head");
        prefix = join(prefix, "tail");
    }
    return parts;
}

std::string lightEnvironmentType(const LightCounts& counts) {
    const std::vector<LightEnvironmentPart> parts = lightEnvironmentParts(counts);
    if (parts.empty()) return "NoLights";
    std::string type = parts.back().type;
    for (size_t i = parts.size() - 1; i-- > 0;) type = "LightPair<" + parts[i].type + ", " + type + ">";
    return type;
}

bool lightEnvironmentUsesQuadLights(const LightCounts& counts) { return counts.quad > 0; }

}  // namespace facet::shaderlib
