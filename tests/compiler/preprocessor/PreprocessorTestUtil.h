#pragma once
// Helpers of the preprocessor tests: run it on text or on files, read its output back, temporary folders.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "facet/compiler/Preprocessor.h"

namespace facet::compiler::testing {

struct Preprocessed {
    SourceManager sources;
    DiagnosticSink diagnostics;
    std::vector<Token> tokens;
    std::vector<FileId> filesRead;

    /// Token texts joined by single spaces, without the final EndOfFile.
    std::string text() const;
    /// The formatted diagnostics (formatDiagnostics).
    std::string messages() const;
    std::vector<DiagCode> codes() const;
    /// Diagnostic i's message (empty if there is none).
    std::string message(size_t i) const;
    /// "path:line:col" of a location.
    std::string where(SourceLoc loc) const;
    /// The first output token with this text (fails the test if there is none).
    const Token& token(std::string_view text) const;
};

/// Preprocesses `text` as the file `path` (in memory).
std::unique_ptr<Preprocessed> preprocessText(std::string text, PreprocessorOptions options = {},
                                             std::string path = "t.slang");
/// Preprocesses a file read from disk.
std::unique_ptr<Preprocessed> preprocessFile(const std::string& path, PreprocessorOptions options = {});

/// `text` without the spaces outside string and character literals (to compare with C's examples).
std::string compact(std::string_view text);

/// A fresh folder under the system's temporary folder, removed with everything in it on destruction.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return m_path; }
    /// Writes `contents` to path()/relative (creating folders); returns the full path.
    std::string write(const std::string& relative, const std::string& contents) const;

private:
    std::filesystem::path m_path;
};

}  // namespace facet::compiler::testing
