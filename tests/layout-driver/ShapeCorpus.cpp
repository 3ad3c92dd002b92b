#include "ShapeCorpus.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace facet::layoutdriver {
namespace {

std::string trim(std::string s) {
    const char* space = " \t\r";
    s.erase(0, s.find_first_not_of(space));
    s.erase(s.find_last_not_of(space) + 1);
    return s;
}

/// The text after `directive` on a line of its own, or "" when no line starts with it.
std::string directiveValue(const std::string& source, const std::string& directive) {
    std::istringstream lines(source);
    for (std::string line; std::getline(lines, line);)
        if (line.rfind(directive, 0) == 0) return trim(line.substr(directive.size()));
    return {};
}

std::vector<std::string> splitArgs(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream parts(text);
    for (std::string part; std::getline(parts, part, ';');)
        if (!trim(part).empty()) out.push_back(trim(part));
    return out;
}

std::vector<Shape> loadCorpus() {
    const std::filesystem::path folder = FACET_LAYOUT_SHAPES_DIR;
    std::vector<Shape> shapes;
    if (std::filesystem::is_directory(folder))
        for (const auto& entry : std::filesystem::directory_iterator(folder)) {
            if (entry.path().extension() != ".slang") continue;
            std::ifstream in(entry.path(), std::ios::binary);
            std::ostringstream text;
            text << in.rdbuf();
            Shape shape;
            shape.name = entry.path().stem().string();
            shape.path = entry.path().string();
            shape.source = text.str();
            shape.typeArgs = splitArgs(directiveValue(shape.source, "//LAYOUT-DRIVER-ARGS:"));
            shape.unsupported = directiveValue(shape.source, "//LAYOUT-DRIVER-UNSUPPORTED:");
            shape.unsupportedGl = directiveValue(shape.source, "//LAYOUT-DRIVER-UNSUPPORTED-GL:");
            shapes.push_back(std::move(shape));
        }
    if (shapes.empty()) {
        std::fprintf(stderr, "layout-driver: no shapes under %s\n", folder.c_str());
        std::abort();
    }
    std::sort(shapes.begin(), shapes.end(), [](const Shape& a, const Shape& b) { return a.name < b.name; });
    return shapes;
}

}  // namespace

const std::vector<Shape>& shapeCorpus() {
    static const std::vector<Shape> corpus = loadCorpus();
    return corpus;
}

const Shape& shapeNamed(const std::string& name) {
    for (const Shape& shape : shapeCorpus())
        if (shape.name == name) return shape;
    std::fprintf(stderr, "layout-driver: no shape named '%s'\n", name.c_str());
    std::abort();
}

}  // namespace facet::layoutdriver
