#include "PreprocessorTestUtil.h"

#include <atomic>
#include <fstream>

#include <unistd.h>

namespace facet::compiler::testing {

std::string Preprocessed::text() const {
    std::string out;
    for (const Token& t : tokens) {
        if (t.kind == TokenKind::EndOfFile) break;
        if (!out.empty()) out += ' ';
        out += t.text;
    }
    return out;
}

std::string Preprocessed::messages() const { return formatDiagnostics(sources, diagnostics); }

std::vector<DiagCode> Preprocessed::codes() const {
    std::vector<DiagCode> out;
    for (const Diagnostic& d : diagnostics.diagnostics()) out.push_back(d.code);
    return out;
}

std::string Preprocessed::message(size_t i) const {
    return i < diagnostics.diagnostics().size() ? diagnostics.diagnostics()[i].message : std::string();
}

std::string Preprocessed::where(SourceLoc loc) const {
    PresumedLoc p = sources.presume(loc);
    if (!p.file) return "<none>";
    return p.file->path + ":" + std::to_string(p.line) + ":" + std::to_string(p.column);
}

const Token& Preprocessed::token(std::string_view text) const {
    for (const Token& t : tokens)
        if (t.text == text) return t;
    ADD_FAILURE() << "no token '" << text << "' in: " << this->text();
    return tokens.back();
}

std::unique_ptr<Preprocessed> preprocessText(std::string text, PreprocessorOptions options, std::string path) {
    auto result = std::make_unique<Preprocessed>();
    FileId file = result->sources.addFile(std::move(path), std::move(text));
    Preprocessor preprocessor(result->sources, result->diagnostics, std::move(options));
    result->tokens = preprocessor.preprocess(file);
    result->filesRead = preprocessor.filesRead();
    return result;  // the Preprocessor is gone: token texts must live in the SourceManager
}

std::unique_ptr<Preprocessed> preprocessFile(const std::string& path, PreprocessorOptions options) {
    auto result = std::make_unique<Preprocessed>();
    Result<FileId> file = result->sources.loadFile(path);
    EXPECT_TRUE(file.ok()) << file.message();
    if (!file.ok()) return result;
    Preprocessor preprocessor(result->sources, result->diagnostics, std::move(options));
    result->tokens = preprocessor.preprocess(file.value());
    result->filesRead = preprocessor.filesRead();
    return result;
}

std::string compact(std::string_view text) {
    std::string out;
    char quote = 0;
    for (size_t i = 0; i < text.size(); ++i) {
        char c = text[i];
        if (quote) {
            out += c;
            if (c == '\\' && i + 1 < text.size()) out += text[++i];
            else if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
            quote = c;
            out += c;
        } else if (c != ' ' && c != '\n' && c != '\t') {
            out += c;
        }
    }
    return out;
}

TempDir::TempDir() {
    static std::atomic<unsigned> next{0};
    m_path = std::filesystem::temp_directory_path() /
             ("facet-pp-test-" + std::to_string(::getpid()) + "-" + std::to_string(next++));
    std::filesystem::remove_all(m_path);
    std::filesystem::create_directories(m_path);
}

TempDir::~TempDir() {
    std::error_code error;
    std::filesystem::remove_all(m_path, error);
}

std::string TempDir::write(const std::string& relative, const std::string& contents) const {
    std::filesystem::path full = m_path / relative;
    std::filesystem::create_directories(full.parent_path());
    std::ofstream(full, std::ios::binary) << contents;
    return full.string();
}

}  // namespace facet::compiler::testing
