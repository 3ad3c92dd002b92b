// Scratch-file writers for the malformed-file tests.
#include "Corruption.h"

#include <cstring>
#include <fstream>

#include "TestFiles.h"

namespace facet::render {

std::vector<uint8_t> readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string writeScratch(const std::string& name, const std::vector<uint8_t>& bytes) {
    std::string path = scratchDir() + "/" + name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    return path;
}

std::string writeScratchJson(const std::string& name, const nlohmann::json& root) {
    std::string text = root.dump();
    return writeScratch(name, std::vector<uint8_t>(text.begin(), text.end()));
}

namespace {

void appendU32(std::vector<uint8_t>& out, uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
}

}  // namespace

std::string writeScratchGlb(const std::string& name, const nlohmann::json& root, const std::vector<uint8_t>& bin) {
    std::string json = root.dump();
    while (json.size() % 4) json += ' ';
    std::vector<uint8_t> payload = bin;
    while (payload.size() % 4) payload.push_back(0);
    std::vector<uint8_t> out;
    out.insert(out.end(), {'g', 'l', 'T', 'F'});
    appendU32(out, 2);
    appendU32(out, uint32_t(12 + 8 + json.size() + (payload.empty() ? 0 : 8 + payload.size())));
    appendU32(out, uint32_t(json.size()));
    appendU32(out, 0x4E4F534A);
    out.insert(out.end(), json.begin(), json.end());
    if (!payload.empty()) {
        appendU32(out, uint32_t(payload.size()));
        appendU32(out, 0x004E4942);
        out.insert(out.end(), payload.begin(), payload.end());
    }
    return writeScratch(name, out);
}

nlohmann::json embeddedBox() {
    std::vector<uint8_t> bytes = readBytes(assimpModel("BoxTextured-glTF-Embedded/BoxTextured.gltf"));
    return nlohmann::json::parse(bytes.begin(), bytes.end());
}

void binaryBox(nlohmann::json& root, std::vector<uint8_t>& bin) {
    std::vector<uint8_t> bytes = readBytes(assimpModel("BoxTextured-glTF-Binary/BoxTextured.glb"));
    uint32_t jsonLength = 0, binLength = 0;
    std::memcpy(&jsonLength, bytes.data() + 12, 4);
    root = nlohmann::json::parse(bytes.begin() + 20, bytes.begin() + 20 + jsonLength);
    std::memcpy(&binLength, bytes.data() + 20 + jsonLength, 4);
    bin.assign(bytes.begin() + 28 + jsonLength, bytes.begin() + 28 + jsonLength + binLength);
}

}  // namespace facet::render
