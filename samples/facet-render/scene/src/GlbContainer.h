#pragma once
// The binary glTF container: header and chunk table checked before anything else reads the file, so a
// truncated or inconsistent .glb is an error instead of an out-of-bounds read in the parser.
#include <cstdint>
#include <string>
#include <vector>

#include "facet/common/Result.h"

namespace facet::render {

/// Where the JSON and BIN chunks of a .glb file lie inside its bytes.
struct GlbChunks {
    size_t jsonOffset = 0;  ///< first byte of the JSON text
    size_t jsonSize = 0;    ///< its length in bytes (trailing space padding included)
    size_t binOffset = 0;   ///< first byte of the BIN payload (0 when absent)
    size_t binSize = 0;     ///< its length; 0 when the file has no BIN chunk
};

/// True when the bytes start with the GLB magic "glTF".
bool isGlb(const std::vector<uint8_t>& bytes);

/// Checks the 12-byte header, the JSON chunk and the optional BIN chunk against the file size.
Result<GlbChunks> parseGlb(const std::vector<uint8_t>& bytes);

}  // namespace facet::render
