// #include: the file name ("file", <file>, or a line that macro-expands to one of them), the search (the
// including file's folder first for "file", then the include paths in order), and the checks before a file
// is entered: #pragma once, a known include guard whose macro is defined, the depth and count limits.
#include <filesystem>

#include "PreprocessorImpl.h"

namespace facet::compiler {

bool Preprocessor::Impl::includeName(const std::vector<Token>& tokens, std::string& fileName, bool& angled,
                                     size_t& consumed) {
    if (tokens.empty()) return false;
    const Token& first = tokens[0];
    if (first.is(TokenKind::StringLiteral)) {
        if (first.text.size() < 2 || first.text.back() != '"') return false;
        fileName.assign(first.text.substr(1, first.text.size() - 2));
        angled = false;
        consumed = 1;
        return true;
    }
    if (!first.is(TokenKind::Less)) return false;
    for (size_t i = 1; i < tokens.size(); ++i) {
        if (!tokens[i].is(TokenKind::Greater)) continue;
        bool written = true;  // all spelled on this line of the file: take the characters as they are
        for (size_t j = 0; j <= i; ++j) written = written && !(tokens[j].flags & kFromMacroExpansion);
        const SourceFile* file = written ? sources.fileOf(first.loc) : nullptr;
        if (file && sources.fileOf(tokens[i].loc) == file) {
            uint32_t begin = first.loc.raw + 1 - file->base, end = tokens[i].loc.raw - file->base;
            fileName.assign(file->contents, begin, end - begin);
        } else {
            fileName = pp::spell(tokens.data() + 1, tokens.data() + i);
        }
        angled = true;
        consumed = i + 1;
        return true;
    }
    return false;
}

void Preprocessor::Impl::handleInclude(pp::FileState& file, const Token& hash, const Token& name) {
    {
        // A <path> is no C token sequence (a backslash, an apostrophe): the lexer's complaints do not apply.
        pp::QuietLex quiet(quietLex);
        readLine(file, line);
    }
    const SourceSpan at = directiveSpan(hash, name);
    std::string fileName;
    bool angled = false;
    size_t consumed = 0;
    std::vector<Token> expanded = takeVector();
    const std::vector<Token>* tokens = &line;
    bool ok = includeName(line, fileName, angled, consumed);
    if (!ok && !line.empty() && !line[0].is(TokenKind::StringLiteral) && !line[0].is(TokenKind::Less)) {
        expandLine(line, expanded, false);  // a computed include
        tokens = &expanded;
        ok = includeName(expanded, fileName, angled, consumed);
    }
    if (!ok || fileName.empty()) {
        SourceSpan where = line.empty() ? at : line[0].span();
        diagnostics.report(DiagCode::MalformedInclude, where,
                           !ok ? "#include expects \"file\" or <file>" : "empty file name in #include");
        recycle(std::move(expanded));
        return;
    }
    warnExtraTokens(*tokens, consumed, "#include");
    recycle(std::move(expanded));

    std::optional<FileId> id = resolveInclude(fileName, angled, file, at);
    if (!id) return;
    if (onceFiles.count(*id)) return;
    auto guard = includeGuards.find(*id);
    if (guard != includeGuards.end() && isDefined(guard->second)) return;
    if (files.size() - 1 >= options.maxIncludeDepth) {
        if (!includeDepthReported)  // once: a file including itself twice would hit it exponentially often
            diagnostics.report(DiagCode::IncludeDepthLimit, at,
                               "#include nested too deeply (limit " + std::to_string(options.maxIncludeDepth) +
                                   ") including '" + fileName + "'");
        includeDepthReported = true;
        return;
    }
    if (includesEntered >= options.maxIncludes) {
        if (!includeLimitReported)
            diagnostics.report(DiagCode::IncludeCountLimit, at,
                               "more than " + std::to_string(options.maxIncludes) +
                                   " #include directives entered a file; the rest are skipped");
        includeLimitReported = true;
        return;
    }
    ++includesEntered;
    pushFile(*id, true);
}

std::optional<FileId> Preprocessor::Impl::resolveInclude(const std::string& fileName, bool angled,
                                                         const pp::FileState& from, SourceSpan at) {
    namespace fs = std::filesystem;
    std::vector<std::string> candidates;
    const fs::path name(fileName);
    if (name.is_absolute()) {
        candidates.push_back(fileName);
    } else {
        if (!angled) {
            fs::path folder = fs::path(sources.file(from.id).path).parent_path();
            candidates.push_back(folder.empty() ? fileName : (folder / name).string());
        }
        for (const std::string& path : options.includePaths)
            candidates.push_back(path.empty() ? fileName : (fs::path(path) / name).string());
    }
    for (const std::string& candidate : candidates)
        if (std::optional<FileId> id = tryLoad(candidate, at)) return id;
    std::string message = "cannot find include file " + (angled ? "<" + fileName + ">" : "\"" + fileName + "\"");
    if (candidates.empty()) {
        message += ": no include paths are set";
    } else {
        message += "; searched ";
        for (size_t i = 0; i < candidates.size(); ++i) message += (i ? ", " : "") + candidates[i];
    }
    diagnostics.report(DiagCode::IncludeNotFound, at, std::move(message));
    return std::nullopt;
}

std::optional<FileId> Preprocessor::Impl::tryLoad(const std::string& path, SourceSpan at) {
    auto found = loadedPaths.find(path);
    if (found != loadedPaths.end()) return found->second;
    std::optional<FileId> result;
    if (sources.fileExists(path)) {
        Result<FileId> loaded = sources.loadFile(path);
        if (loaded.ok()) result = loaded.value();
        else diagnostics.report(DiagCode::CannotOpenFile, at, loaded.message());
    }
    loadedPaths.emplace(path, result);
    return result;
}

}  // namespace facet::compiler
