// GLB header and chunk validation (glTF 2.0 spec, "Binary glTF Layout").
#include "GlbContainer.h"

#include <cstring>

namespace facet::render {

namespace {

constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON" read little-endian
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"

uint32_t readU32(const std::vector<uint8_t>& bytes, size_t offset) {
    // GLB is little-endian; assemble bytes explicitly rather than assume the host order.
    return uint32_t(bytes[offset]) | uint32_t(bytes[offset + 1]) << 8 | uint32_t(bytes[offset + 2]) << 16 |
           uint32_t(bytes[offset + 3]) << 24;
}

}  // namespace

bool isGlb(const std::vector<uint8_t>& bytes) {
    return bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
}

Result<GlbChunks> parseGlb(const std::vector<uint8_t>& bytes) {
    if (bytes.size() < 20)
        return makeError("truncated GLB: " + std::to_string(bytes.size()) + " bytes, the header needs 20");
    if (!isGlb(bytes)) return makeError("not a GLB file (magic is not 'glTF')");
    uint32_t version = readU32(bytes, 4), length = readU32(bytes, 8);
    if (version != 2) return makeError("GLB version " + std::to_string(version) + " is not supported (only 2)");
    if (length > bytes.size())
        return makeError("truncated GLB: the header says " + std::to_string(length) + " bytes, the file has " +
                         std::to_string(bytes.size()));
    if (length < 20) return makeError("GLB length field " + std::to_string(length) + " is smaller than its header");

    GlbChunks chunks;
    uint32_t jsonLength = readU32(bytes, 12), jsonType = readU32(bytes, 16);
    if (jsonType != kChunkJson) return makeError("the first GLB chunk is not JSON");
    if (uint64_t(20) + jsonLength > length)
        return makeError("truncated GLB: the JSON chunk (" + std::to_string(jsonLength) +
                         " bytes) runs past the end of the file");
    if (jsonLength == 0) return makeError("the GLB JSON chunk is empty");
    chunks.jsonOffset = 20;
    chunks.jsonSize = jsonLength;

    // Chunks start on 4-byte boundaries; a writer that forgot the padding is tolerated by rounding up only
    // when the rounded offset still fits.
    uint64_t next = 20ull + jsonLength;
    if (next % 4 != 0 && (next + 3) / 4 * 4 + 8 <= length) next = (next + 3) / 4 * 4;
    if (next + 8 <= length) {
        uint32_t binLength = readU32(bytes, size_t(next)), binType = readU32(bytes, size_t(next) + 4);
        if (binType == kChunkBin) {
            if (next + 8 + binLength > length)
                return makeError("truncated GLB: the BIN chunk (" + std::to_string(binLength) +
                                 " bytes) runs past the end of the file");
            chunks.binOffset = size_t(next) + 8;
            chunks.binSize = binLength;
        }
        // Other chunk types are to be ignored (spec), so an unknown second chunk is not an error.
    } else if (next < length) {
        return makeError("truncated GLB: " + std::to_string(length - next) + " stray bytes after the JSON chunk");
    }
    return chunks;
}

}  // namespace facet::render
