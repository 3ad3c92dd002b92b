#pragma once
// How facet-run prints a buffer: one 32-bit word per line, eight uppercase hexadecimal digits ("3F800000"), so
// outputs compare byte for byte with the corpus's .expected files.
#include <cstdint>
#include <string>
#include <vector>

namespace facet::run {

/// The words of little-endian buffer bytes (a trailing partial word is padded with zero bytes).
std::vector<uint32_t> wordsOf(const std::vector<uint8_t>& bytes);

/// The lines for `words`, each "XXXXXXXX\n".
std::string formatWords(const std::vector<uint32_t>& words);

}  // namespace facet::run
