#pragma once
// Golden-file plumbing shared by every golden test (ASTs, diagnostics, IR, GLSL, reflection JSON, images):
// listing inputs, reading expected outputs, and rewriting them instead when FACET_UPDATE_GOLDEN=1 is set (the
// project's one flag for regenerating goldens).
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

namespace facet::test {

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

/// The whole file, or empty when it cannot be read.
inline std::string readText(const std::filesystem::path& path) {
    std::string text;
    readText(path, text);
    return text;
}

inline void writeText(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
}

/// `actual` must equal the golden file; under FACET_UPDATE_GOLDEN=1 the file is rewritten instead. A failure
/// names the file and how to regenerate it.
inline void expectGolden(const std::filesystem::path& golden, const std::string& actual) {
    if (updatingGoldens()) {
        writeText(golden, actual);
        return;
    }
    std::string expected;
    if (!readText(golden, expected)) {
        ADD_FAILURE() << golden << " is missing; run the test with FACET_UPDATE_GOLDEN=1 to write it";
        return;
    }
    EXPECT_EQ(actual, expected) << "for " << golden.string()
                                << " (FACET_UPDATE_GOLDEN=1 rewrites it; review the difference)";
}

/// The options of a golden program's first line `//FACETC-ARGS: -entry main -stage compute ...` (none without
/// that line): what facetc is run with for its golden.
inline std::vector<std::string> facetcArgumentsOf(const std::string& source) {
    const std::string marker = "//FACETC-ARGS:";
    std::vector<std::string> args;
    if (source.rfind(marker, 0) != 0) return args;
    std::istringstream line(source.substr(marker.size(), source.find('\n') - marker.size()));
    for (std::string word; line >> word;) args.push_back(word);
    return args;
}

/// A gtest-safe parameter name for a file name: letters and digits only.
inline std::string testNameOf(const std::string& fileName) {
    std::string out;
    for (char c : fileName.substr(0, fileName.rfind('.'))) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    return out;
}

}  // namespace facet::test
