#include "JsonWriter.h"

#include <cstdio>

namespace facet::compiler {

void JsonWriter::indent() { m_out.append(m_first.size() * 2, ' '); }

void JsonWriter::string(std::string_view s) {
    m_out += '"';
    for (char c : s) {
        switch (c) {
            case '"': m_out += "\\\""; break;
            case '\\': m_out += "\\\\"; break;
            case '\n': m_out += "\\n"; break;
            case '\t': m_out += "\\t"; break;
            default:
                if (static_cast<unsigned char>(c) < 0x20) {
                    char buf[8];
                    std::snprintf(buf, sizeof buf, "\\u%04x", c);
                    m_out += buf;
                } else {
                    m_out += c;
                }
        }
    }
    m_out += '"';
}

void JsonWriter::prefix(std::string_view key) {
    if (!m_first.empty()) {
        if (!m_first.back()) m_out += ',';
        if (m_oneLineDepth) {
            if (!m_first.back()) m_out += ' ';
        } else {
            m_out += '\n';
            indent();
        }
        m_first.back() = false;
    }
    if (!key.empty()) {
        string(key);
        m_out += ": ";
    }
}

void JsonWriter::beginObject(std::string_view key, bool oneLine) {
    prefix(key);
    m_out += '{';
    m_first.push_back(true);
    if (oneLine || m_oneLineDepth) ++m_oneLineDepth;
}

void JsonWriter::endObject() {
    bool empty = m_first.back();
    m_first.pop_back();
    if (m_oneLineDepth) {
        --m_oneLineDepth;
        m_out += '}';
        return;
    }
    if (!empty) {
        m_out += '\n';
        indent();
    }
    m_out += '}';
    if (m_first.empty()) m_out += '\n';
}

void JsonWriter::beginArray(std::string_view key) {
    prefix(key);
    m_out += '[';
    m_first.push_back(true);
    if (m_oneLineDepth) ++m_oneLineDepth;
}

void JsonWriter::endArray() {
    bool empty = m_first.back();
    m_first.pop_back();
    if (m_oneLineDepth) {
        --m_oneLineDepth;
        m_out += ']';
        return;
    }
    if (!empty) {
        m_out += '\n';
        indent();
    }
    m_out += ']';
}

void JsonWriter::field(std::string_view key, std::string_view value) {
    prefix(key);
    string(value);
}

void JsonWriter::field(std::string_view key, int64_t value) {
    prefix(key);
    m_out += std::to_string(value);
}

void JsonWriter::field(std::string_view key, bool value) {
    prefix(key);
    m_out += value ? "true" : "false";
}

void JsonWriter::numbers(std::string_view key, const std::vector<int64_t>& values) {
    prefix(key);
    m_out += '[';
    for (size_t i = 0; i < values.size(); ++i) m_out += (i ? ", " : "") + std::to_string(values[i]);
    m_out += ']';
}

}  // namespace facet::compiler
