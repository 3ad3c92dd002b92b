#pragma once
// Helpers that write deliberately broken glTF files into the test scratch directory.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace facet::render {

/// The whole file as bytes.
std::vector<uint8_t> readBytes(const std::string& path);

/// Writes bytes to scratchDir()/name and returns the full path.
std::string writeScratch(const std::string& name, const std::vector<uint8_t>& bytes);

/// Writes JSON text to scratchDir()/name and returns the full path.
std::string writeScratchJson(const std::string& name, const nlohmann::json& root);

/// Builds a .glb (JSON chunk padded with spaces, BIN chunk with zeros) in scratchDir()/name.
std::string writeScratchGlb(const std::string& name, const nlohmann::json& root, const std::vector<uint8_t>& bin);

/// The JSON of BoxTextured-glTF-Embedded (buffers and image as data URIs, so it stands alone anywhere).
nlohmann::json embeddedBox();

/// The JSON chunk and BIN payload of BoxTextured-glTF-Binary.
void binaryBox(nlohmann::json& root, std::vector<uint8_t>& bin);

}  // namespace facet::render
