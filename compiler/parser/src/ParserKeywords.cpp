// The words the parser treats specially (keywords, reserved words, builtin type names) and the line locator
// that gives every node its line and column.
#include <algorithm>
#include <array>

#include "ParserImpl.h"

namespace facet::compiler::detail {

namespace {

struct KeywordEntry {
    std::string_view text;
    Keyword keyword;
    bool reserved;
};

// Sorted by text; storage modifiers that can never be names are here as reserved non-keywords. `in`, `out`
// and `inout` are modifiers only before another word (parsePrefix), and names elsewhere, as in Slang.
constexpr KeywordEntry kKeywords[] = {
    {"This", Keyword::ThisType, true},
    {"__generic", Keyword::Generic, true},
    {"__import", Keyword::LegacyImport, true},
    {"__include", Keyword::Include, false},
    {"__init", Keyword::Init, true},
    {"__subscript", Keyword::Subscript, true},
    {"associatedtype", Keyword::AssociatedType, true},
    {"break", Keyword::Break, true},
    {"case", Keyword::Case, true},
    {"cbuffer", Keyword::CBuffer, true},
    {"class", Keyword::Class, true},
    {"const", Keyword::None, true},
    {"continue", Keyword::Continue, true},
    {"default", Keyword::Default, true},
    {"discard", Keyword::Discard, true},
    {"do", Keyword::Do, true},
    {"else", Keyword::Else, true},
    {"enum", Keyword::Enum, true},
    {"extension", Keyword::Extension, true},
    {"extern", Keyword::None, true},
    {"false", Keyword::False, true},
    {"for", Keyword::For, true},
    {"func", Keyword::Func, false},
    {"groupshared", Keyword::None, true},
    {"if", Keyword::If, true},
    {"implementing", Keyword::Implementing, false},
    {"import", Keyword::Import, true},
    {"in", Keyword::None, false},
    {"inout", Keyword::None, false},
    {"interface", Keyword::Interface, true},
    {"let", Keyword::Let, true},
    {"module", Keyword::Module, false},
    {"namespace", Keyword::Namespace, true},
    {"operator", Keyword::Operator, true},
    {"out", Keyword::None, false},
    {"property", Keyword::Property, false},
    {"return", Keyword::Return, true},
    {"static", Keyword::None, true},
    {"struct", Keyword::Struct, true},
    {"switch", Keyword::Switch, true},
    {"tbuffer", Keyword::TBuffer, true},
    {"this", Keyword::This, true},
    {"true", Keyword::True, true},
    {"typealias", Keyword::Typealias, true},
    {"typedef", Keyword::Typedef, true},
    {"typename", Keyword::Typename, false},
    {"uniform", Keyword::None, true},
    {"using", Keyword::Using, false},
    {"var", Keyword::Var, true},
    {"where", Keyword::Where, false},
    {"while", Keyword::While, true},
};

/// First-character buckets of kKeywords: most identifiers are rejected by one table read.
struct KeywordIndex {
    std::array<uint8_t, 128> begin{};
    std::array<uint8_t, 128> end{};
    KeywordIndex() {
        for (uint8_t i = 0; i < std::size(kKeywords); ++i) {
            auto c = uint8_t(kKeywords[i].text[0]);
            if (begin[c] == end[c]) begin[c] = i;
            end[c] = uint8_t(i + 1);
        }
    }
};

const KeywordEntry* findKeyword(std::string_view word) {
    static const KeywordIndex index;
    if (word.size() < 2 || uint8_t(word[0]) >= 128) return nullptr;
    auto c = uint8_t(word[0]);
    for (uint8_t i = index.begin[c]; i < index.end[c]; ++i)
        if (kKeywords[i].text == word) return &kKeywords[i];
    return nullptr;
}

}  // namespace

Keyword keywordOf(std::string_view word) {
    const KeywordEntry* entry = findKeyword(word);
    return entry ? entry->keyword : Keyword::None;
}

bool isReservedWord(std::string_view word) {
    const KeywordEntry* entry = findKeyword(word);
    return entry && entry->reserved;
}

bool isBuiltinTypeName(std::string_view word) {
    static constexpr std::string_view kScalars[] = {
        "bool",       "int",      "uint",     "dword",     "half",      "float",     "double",   "min16float",
        "min10float", "min16int", "min12int", "min16uint", "int8_t",    "uint8_t",   "int16_t",  "uint16_t",
        "int32_t",    "uint32_t", "int64_t",  "uint64_t",  "float16_t", "float32_t", "float64_t"};
    if (word == "vector" || word == "matrix" || word == "void") return true;
    auto dim = [](char c) { return c >= '1' && c <= '4'; };
    for (std::string_view scalar : kScalars) {
        if (word.substr(0, scalar.size()) != scalar) continue;
        std::string_view rest = word.substr(scalar.size());
        if (rest.empty() || (rest.size() == 1 && dim(rest[0])) ||
            (rest.size() == 3 && dim(rest[0]) && rest[1] == 'x' && dim(rest[2])))
            return true;
    }
    return false;
}

void LineLocator::locate(SourceLoc loc, uint32_t& line, uint32_t& column) {
    uint32_t raw = loc.raw;
    if (m_file && raw >= m_lineBegin && raw < m_lineEnd) {
        line = m_lineIndex + 1;
        column = raw - m_lineBegin + 1;
        return;
    }
    if (!m_file || raw < m_file->base || raw > m_file->base + m_file->contents.size()) {
        m_file = m_sources.fileOf(loc);
        m_lineIndex = 0;
        if (!m_file) {
            line = column = 0;
            return;
        }
    }
    const std::vector<uint32_t>& starts = m_file->lineStarts;
    uint32_t offset = raw - m_file->base;
    uint32_t index = m_lineIndex;
    // Locations mostly move forward a line or two: step before searching.
    int steps = 0;
    if (index < starts.size() && starts[index] <= offset) {
        while (index + 1 < starts.size() && starts[index + 1] <= offset && steps < 8) ++index, ++steps;
    }
    if (index >= starts.size() || starts[index] > offset || (index + 1 < starts.size() && starts[index + 1] <= offset))
        index = uint32_t(std::upper_bound(starts.begin(), starts.end(), offset) - starts.begin()) - 1;
    m_lineIndex = index;
    m_lineBegin = m_file->base + starts[index];
    m_lineEnd = index + 1 < starts.size() ? m_file->base + starts[index + 1]
                                          : m_file->base + uint32_t(m_file->contents.size()) + 1;
    line = index + 1;
    column = offset - starts[index] + 1;
}

}  // namespace facet::compiler::detail
