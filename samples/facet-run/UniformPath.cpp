#include "UniformPath.h"

#include <cctype>
#include <charconv>

namespace facet::run {

Result<std::vector<PathSegment>> parseFieldPath(std::string_view path) {
    std::vector<PathSegment> segments;
    size_t pos = 0;
    auto bad = [&](const std::string& why) { return makeError("bad field path '" + std::string(path) + "': " + why); };
    while (pos < path.size()) {
        if (path[pos] == '[') {
            if (segments.empty()) return bad("it starts with an index");
            size_t close = path.find(']', pos);
            if (close == std::string_view::npos) return bad("'[' without ']'");
            std::string_view digits = path.substr(pos + 1, close - pos - 1);
            PathSegment index;
            auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), index.index);
            if (digits.empty() || error != std::errc() || end != digits.data() + digits.size())
                return bad("'" + std::string(digits) + "' is not an array index");
            segments.push_back(index);
            pos = close + 1;
            continue;
        }
        if (path[pos] == '.') {
            if (segments.empty()) return bad("it starts with '.'");
            ++pos;
        }
        size_t begin = pos;
        while (pos < path.size() &&
               (std::isalnum(static_cast<unsigned char>(path[pos])) || path[pos] == '_' || path[pos] == '$'))
            ++pos;
        if (pos == begin) return bad("expected a field name at column " + std::to_string(begin + 1));
        segments.push_back({std::string(path.substr(begin, pos - begin)), 0});
    }
    if (segments.empty()) return bad("it is empty");
    return segments;
}

std::string pathText(const std::vector<PathSegment>& segments, size_t first) {
    std::string text;
    for (size_t i = first; i < segments.size(); ++i) {
        if (segments[i].isIndex()) {
            text += "[" + std::to_string(segments[i].index) + "]";
        } else {
            if (!text.empty()) text += ".";
            text += segments[i].field;
        }
    }
    return text;
}

}  // namespace facet::run
