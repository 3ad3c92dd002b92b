// loadGltfScene: file -> container check -> JSON schema check -> tinygltf -> Scene. Each stage validates what
// the next one would otherwise trust.
#include "facet/render/GltfLoader.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "GlbContainer.h"
#include "GltfMaterials.h"
#include "GltfMeshes.h"
#include "GltfNodes.h"
#include "GltfSchema.h"

namespace facet::render {

namespace {

constexpr uint64_t kMaxFileBytes = uint64_t(1) << 30;  // tinygltf takes sizes as unsigned int

Result<std::vector<uint8_t>> readFile(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return makeError("cannot open the file (missing or not a file)");
    uint64_t size = std::filesystem::file_size(path, ec);
    if (ec) return makeError("cannot read the file size: " + ec.message());
    if (size > kMaxFileBytes) return makeError("the file is " + std::to_string(size) + " bytes, more than the supported 1 GiB");
    std::ifstream in(path, std::ios::binary);
    std::vector<uint8_t> bytes(size);
    if (!in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size))) return makeError("cannot read the file");
    return bytes;
}

std::string percentDecode(const std::string& uri) {
    std::string out;
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(uint8_t(uri[i + 1])) && std::isxdigit(uint8_t(uri[i + 2]))) {
            out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

// Checks what the schema cannot: the glTF version, required extensions, and that external buffer files
// exist (tinygltf's own message for a missing .bin does not say which buffer).
Status checkDocument(const nlohmann::json& root, const std::string& baseDir, const GlbChunks* glb) {
    std::string version = root["asset"]["version"].get<std::string>();
    if (version.rfind("2.", 0) != 0) return makeError("glTF version '" + version + "' is not supported (only 2.x)");
    if (root.contains("extensionsRequired"))
        for (const auto& ext : root["extensionsRequired"]) {
            std::string name = ext.get<std::string>();
            if (name != "KHR_lights_punctual" && name != "KHR_materials_emissive_strength")
                return makeError("the file requires extension " + name + ", which is not supported");
        }
    if (!root.contains("buffers")) return Status::success();
    const auto& buffers = root["buffers"];
    for (size_t i = 0; i < buffers.size(); ++i) {
        const auto& buffer = buffers[i];
        uint64_t length = buffer["byteLength"].get<uint64_t>();
        std::string where = " (buffer " + std::to_string(i) + ")";
        if (!buffer.contains("uri")) {
            if (!glb || i != 0) return makeError("the buffer has no uri and is not a .glb BIN chunk" + where);
            if (glb->binSize < length)
                return makeError("the BIN chunk has " + std::to_string(glb->binSize) + " bytes, the buffer needs " +
                                 std::to_string(length) + where);
            continue;
        }
        std::string uri = buffer["uri"].get<std::string>();
        if (uri.rfind("data:", 0) == 0) continue;
        std::filesystem::path file = std::filesystem::path(baseDir) / percentDecode(uri);
        std::error_code ec;
        if (!std::filesystem::is_regular_file(file, ec))
            return makeError("the buffer file '" + uri + "' is missing" + where);
        uint64_t size = std::filesystem::file_size(file, ec);
        if (ec || size < length)
            return makeError("the buffer file '" + uri + "' has " + std::to_string(size) + " bytes, byteLength says " +
                             std::to_string(length) + where);
    }
    return Status::success();
}

void appendLines(std::vector<std::string>& out, const std::string& text, const std::string& prefix) {
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
        if (!line.empty()) out.push_back(prefix + line);
}

Result<Scene> load(const std::string& path) {
    auto bytes = readFile(path);
    FACET_TRY(bytes);
    std::string baseDir = std::filesystem::path(path).parent_path().string();
    bool binary = isGlb(*bytes) || std::filesystem::path(path).extension() == ".glb";
    GlbChunks chunks;
    if (binary) {
        auto parsed = parseGlb(*bytes);
        FACET_TRY(parsed);
        chunks = *parsed;
    } else {
        chunks.jsonSize = bytes->size();
    }
    const auto* jsonBegin = bytes->data() + chunks.jsonOffset;
    nlohmann::json root;
    try {
        root = nlohmann::json::parse(jsonBegin, jsonBegin + chunks.jsonSize);
    } catch (const nlohmann::json::exception& e) {
        return makeError(std::string("invalid JSON: ") + e.what());
    }
    FACET_TRY(checkGltfSchema(root));
    FACET_TRY(checkImageBufferViews(root));
    FACET_TRY(checkDocument(root, baseDir, binary ? &chunks : nullptr));

    tinygltf::TinyGLTF parser;
    parser.SetImageLoader(decodeGltfImage, nullptr);
    tinygltf::Model model;
    std::string error, warning;
    bool ok = binary ? parser.LoadBinaryFromMemory(&model, &error, &warning, bytes->data(), unsigned(bytes->size()), baseDir)
                     : parser.LoadASCIIFromString(&model, &error, &warning, reinterpret_cast<const char*>(bytes->data()),
                                                  unsigned(bytes->size()), baseDir);
    if (!ok) {
        while (!error.empty() && (error.back() == '\n' || error.back() == ' ')) error.pop_back();
        return makeError("tinygltf: " + (error.empty() ? std::string("parsing failed") : error));
    }

    Scene scene;
    scene.name = std::filesystem::path(path).stem().string();
    appendLines(scene.warnings, warning, "tinygltf: ");
    if (!error.empty()) appendLines(scene.warnings, error, "tinygltf: ");  // non-fatal messages land here too
    for (const std::string& ext : model.extensionsUsed)
        if (ext != "KHR_lights_punctual" && ext != "KHR_materials_emissive_strength" && ext != "KHR_texture_transform")
            scene.warnings.push_back("extension " + ext + " is ignored");
    if (!model.skins.empty()) scene.warnings.push_back("skins ignored (bind pose drawn)");
    if (!model.animations.empty()) scene.warnings.push_back("animations ignored");

    FACET_TRY(convertMaterials(model, scene));
    auto meshes = convertMeshes(model, scene);
    FACET_TRY(meshes);
    FACET_TRY(placeNodes(model, *meshes, scene));
    computeBounds(scene);
    if (scene.draws.empty()) scene.warnings.push_back("the scene draws nothing");
    return scene;
}

}  // namespace

Result<Scene> loadGltfScene(const std::string& path) {
    auto scene = load(path);
    if (!scene.ok()) return makeError(path + ": error: " + scene.error().message);
    return scene;
}

}  // namespace facet::render
