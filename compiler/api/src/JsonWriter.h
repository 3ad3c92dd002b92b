#pragma once
// A small streaming JSON writer: objects and arrays nest, keys keep the order they are written in, strings
// are escaped. Arrays of numbers print on one line so layouts stay readable, and so does an object begun with
// `oneLine` (with everything inside it), as slangc prints bindings: {"kind": "uniform", "offset": 0, ...}.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace facet::compiler {

class JsonWriter {
public:
    void beginObject(std::string_view key = {}, bool oneLine = false);
    void endObject();
    void beginArray(std::string_view key = {});
    void endArray();
    void field(std::string_view key, std::string_view value);
    void field(std::string_view key, const char* value) { field(key, std::string_view(value)); }
    void field(std::string_view key, int64_t value);
    void field(std::string_view key, uint32_t value) { field(key, int64_t(value)); }
    void field(std::string_view key, int value) { field(key, int64_t(value)); }
    void field(std::string_view key, bool value);
    void numbers(std::string_view key, const std::vector<int64_t>& values);
    const std::string& text() const { return m_out; }

private:
    void prefix(std::string_view key);
    void indent();
    void string(std::string_view s);

    std::string m_out;
    std::vector<bool> m_first;  // per open container: nothing written in it yet
    size_t m_oneLineDepth = 0;  // open containers from the outermost one-line object in; 0: none
};

}  // namespace facet::compiler
