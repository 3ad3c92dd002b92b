#pragma once
// How facet-run prints a buffer. By default one 32-bit word per line, eight uppercase hexadecimal digits
// ("3F800000"), so outputs compare byte for byte with the corpus's .expected files. Slang's harness text
// (render-test's writeBinding) is the other form: `-output-using-type` prints a "type: float" line and each
// element as its scalar type; without it each word is "%X" (no leading zeros). FileCheck runs on that text.
#include <cstdint>
#include <string>
#include <vector>

#include "facet/compiler/layout/TypeLayout.h"

namespace facet::run {

/// The words of little-endian buffer bytes (a trailing partial word is padded with zero bytes).
std::vector<uint32_t> wordsOf(const std::vector<uint8_t>& bytes);

/// The lines for `words`, each "XXXXXXXX\n".
std::string formatWords(const std::vector<uint32_t>& words);

/// Slang's harness text of one buffer whose reflected node is `resource` (null: untyped). With `usingType`
/// the element's scalar type decides (float, double, half: "%f"; int32_t, int64_t: signed; uint32_t, uint64_t:
/// unsigned; bool and structs: hex); without, every word is "%X".
std::string formatSlangText(const std::vector<uint32_t>& words, const compiler::layout::TypeLayout* resource,
                            bool usingType);

}  // namespace facet::run
