#include "WordPrinter.h"

#include <cstdio>

namespace facet::run {

std::vector<uint32_t> wordsOf(const std::vector<uint8_t>& bytes) {
    std::vector<uint32_t> words((bytes.size() + 3) / 4, 0);
    for (size_t i = 0; i < bytes.size(); ++i) words[i / 4] |= uint32_t(bytes[i]) << (8 * (i % 4));
    return words;
}

std::string formatWords(const std::vector<uint32_t>& words) {
    std::string text;
    text.reserve(words.size() * 9);
    char line[16];
    for (uint32_t word : words) {
        std::snprintf(line, sizeof line, "%08X\n", word);
        text += line;
    }
    return text;
}

}  // namespace facet::run
