#pragma once
// The reader every directive parser of facet-run shares (//TEST_INPUT values and options, //TEST lines): one
// line's text left to right, every error carrying the file:line:col where it stopped.
#include <cctype>
#include <cstring>
#include <string>
#include <string_view>

#include "TestDirectives.h"

namespace facet::run {

/// Reads one directive's text left to right; every error it makes carries the column it stopped at.
class DirectiveReader {
public:
    DirectiveReader(std::string_view text, const DirectiveLocation& start) : m_text(text), m_start(start) {}

    DirectiveLocation here() const {
        DirectiveLocation at = m_start;
        at.column += uint32_t(m_pos);
        return at;
    }
    Error errorHere(const std::string& message) const { return makeError(here().text() + ": error: " + message); }

    void skipSpace() {
        while (m_pos < m_text.size() && std::isspace(static_cast<unsigned char>(m_text[m_pos]))) ++m_pos;
    }
    bool atEnd() {
        skipSpace();
        return m_pos >= m_text.size();
    }
    char peek() {
        skipSpace();
        return m_pos < m_text.size() ? m_text[m_pos] : '\0';
    }
    bool accept(char c) {
        if (peek() != c) return false;
        ++m_pos;
        return true;
    }
    Status expect(char c, const char* what) {
        if (accept(c)) return {};
        return errorHere(std::string("expected '") + c + "' " + what + found());
    }
    /// A word made of identifier characters; empty when the next character starts none.
    std::string_view word() {
        skipSpace();
        size_t begin = m_pos;
        while (m_pos < m_text.size() &&
               (std::isalnum(static_cast<unsigned char>(m_text[m_pos])) || m_text[m_pos] == '_'))
            ++m_pos;
        return m_text.substr(begin, m_pos - begin);
    }
    /// Returns true and consumes `keyword` when it is the next word.
    bool acceptWord(std::string_view keyword) {
        size_t saved = m_pos;
        if (word() == keyword) return true;
        m_pos = saved;
        return false;
    }
    /// A parameter path: identifiers joined by '.', with [index] suffixes ("gParams.items[1].count").
    std::string_view path() {
        skipSpace();
        size_t begin = m_pos;
        while (m_pos < m_text.size() &&
               (std::isalnum(static_cast<unsigned char>(m_text[m_pos])) || std::strchr("_.[]$", m_text[m_pos])))
            ++m_pos;
        return m_text.substr(begin, m_pos - begin);
    }
    /// A type name with generic arguments ("LightPair<PointLight, LightArray<PointLight, 4> >").
    std::string typeName() {
        skipSpace();
        std::string name(word());
        if (name.empty() || peek() != '<') return name;
        int depth = 0;
        while (m_pos < m_text.size()) {
            char c = m_text[m_pos++];
            if (c == '<') ++depth;
            if (c == '>') --depth;
            if (!std::isspace(static_cast<unsigned char>(c))) name += c;
            if (c == ',') name += ' ';
            if (depth == 0) break;
        }
        return name;
    }
    /// A data word's text: everything up to a separator.
    std::string_view token() {
        skipSpace();
        size_t begin = m_pos;
        while (m_pos < m_text.size() && !std::isspace(static_cast<unsigned char>(m_text[m_pos])) &&
               !std::strchr(",[](){}:;", m_text[m_pos]))
            ++m_pos;
        return m_text.substr(begin, m_pos - begin);
    }
    std::string found() {
        if (atEnd()) return ", found the end of the line";
        return ", found '" + std::string(m_text.substr(m_pos, 12)) + "'";
    }

    /// The next character without skipping space (for "name:" detection).
    size_t position() const { return m_pos; }
    void rewind(size_t position) { m_pos = position; }
    /// The rest of the line from here, trimmed.
    std::string_view rest() {
        skipSpace();
        std::string_view tail = m_text.substr(m_pos);
        while (!tail.empty() && std::isspace(static_cast<unsigned char>(tail.back()))) tail.remove_suffix(1);
        m_pos = m_text.size();
        return tail;
    }

private:
    std::string_view m_text;
    DirectiveLocation m_start;
    size_t m_pos = 0;
};

}  // namespace facet::run
