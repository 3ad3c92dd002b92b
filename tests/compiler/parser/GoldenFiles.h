#pragma once
// Golden-file plumbing shared by the AST and diagnostics tests: listing inputs, reading expected outputs, and
// rewriting them instead when FACET_UPDATE_GOLDEN=1 is set (the project's one flag for regenerating goldens).
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace facet::compiler::test {

inline bool updatingGoldens() {
    const char* value = std::getenv("FACET_UPDATE_GOLDEN");
    return value && std::string(value) == "1";
}

/// `relative` (to the repository root) as an absolute path.
inline std::filesystem::path sourcePath(const std::string& relative) {
    return std::filesystem::path(FACET_SOURCE_DIR) / relative;
}

/// The names (not paths) of the files in `dir` ending in `extension`, sorted.
inline std::vector<std::string> listFiles(const std::filesystem::path& dir, const std::string& extension) {
    std::vector<std::string> names;
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(dir, error))
        if (entry.is_regular_file() && entry.path().extension() == extension)
            names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

inline bool readText(const std::filesystem::path& path, std::string& out) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream text;
    text << in.rdbuf();
    out = text.str();
    return true;
}

inline void writeText(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
}

/// A gtest-safe parameter name for a file name: letters and digits only.
inline std::string testNameOf(const std::string& fileName) {
    std::string out;
    for (char c : fileName.substr(0, fileName.rfind('.'))) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    return out;
}

}  // namespace facet::compiler::test
