#pragma once
// The preprocessor: a translation unit's files to one stream of tokens, as the C preprocessor does it for
// HLSL and Slang. After it, the tokens hold no directives and no macro names that can still be expanded, and
// end with exactly one EndOfFile.
//
// What it does, and the choices where C leaves room:
// - #include "file" looks in the including file's folder first, then in the include paths in order;
//   #include <file> in the include paths only. A name that is neither form is macro-expanded first
//   (computed includes). #pragma once works by file identity (SourceManager dedups by canonical path), and a
//   file wrapped whole in `#ifndef G / #define G ... #endif` is not read again while G is defined.
// - Macros follow C: object-like and function-like, variadic (`...`, __VA_ARGS__, and the GNU `, ##
//   __VA_ARGS__` comma elision), `#` and `##`, arguments expanded before substitution except next to # or ##,
//   rescanning, and a macro is never expanded inside its own expansion (a disabled macro's name read during
//   its expansion is "painted" and stays unexpanded for good). A redefinition with a different body is a
//   warning (E0114, as DXC and Slang do) and the new body wins; an identical one is silent.
// - #if/#elif evaluate C integer constant expressions in 64 bits (signed or unsigned as C says); identifiers
//   that remain after expansion are 0, except `true` (1) and `false` (0), as in C++ and HLSL.
// - #error is an error, #warning a warning. #line is checked for its form and otherwise ignored: locations
//   always stay those of the real files. Pragmas other than `once` are ignored (so `pack_matrix` is not
//   honoured here). A `#` alone on a line is allowed.
// - Predefined: __FILE__ (a string literal), __LINE__, __COUNTER__, and, as Slang predefines them for .slang
//   sources, __SLANG__ 1, __SLANG_COMPILER__ 1, __HLSL_VERSION 2018 and __HLSL__ 0 (a -D of the same name
//   replaces one of these silently).
// - As GCC does: a directive between a macro's name and its arguments is processed; an invocation's
//   arguments do not run past the end of the file the name is in; the lexer's complaints about text in a
//   skipped group (an apostrophe in prose) are dropped, except an unterminated comment.
// - Not supported: __VA_OPT__, _Pragma, __has_include, #include_next.
// - Errors are recovered from: a directive with an error does nothing (a faulty #define defines nothing) and
//   the rest of its line is skipped; a faulty invocation is dropped; a faulty #if is false.
//
// Locations: tokens spelled in a macro body take the location of the macro's name at the outermost
// expansion site, so every location is in a real file; tokens that came from a macro argument keep the
// location where the argument was written. Both carry kFromMacroExpansion. Token texts that exist in no file
// (pasted, stringized, __LINE__, __FILE__) live in the SourceManager (storeText).
//
// Limits, each with its own diagnostic: include depth, number of includes entered, macro expansion depth,
// tokens produced by one use of a macro in the file (an exponential macro stops there: the substitution in
// progress is dropped and the rest of that expansion is left unexpanded), tokens produced by expansion in the whole translation unit (after which
// nothing more is expanded), #if expression nesting. Macro-heavy code of 50,000 lines charges a few million
// tokens, far below the defaults.
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/Token.h"

namespace facet::compiler {

struct PreprocessorOptions {
    std::vector<std::string> includePaths;                     // -I, searched in order
    std::vector<std::pair<std::string, std::string>> defines;  // -D NAME=VALUE (VALUE may be empty; NAME may be F(x))
    uint32_t maxIncludeDepth = 64, maxExpansionDepth = 200;
    uint32_t maxIncludes = 10000;                // #include directives that enter a file, per translation unit
    uint32_t maxTokensPerExpansion = 1u << 20;   // tokens produced by one use of a macro (nested ones included)
    uint32_t maxExpandedTokens = 1u << 24;       // tokens produced by macro expansion, per translation unit
    uint32_t maxExpressionDepth = 256;           // nesting of parentheses and operators in #if
};

class Preprocessor {
public:
    Preprocessor(SourceManager& sources, DiagnosticSink& diagnostics, PreprocessorOptions options);
    ~Preprocessor();
    Preprocessor(const Preprocessor&) = delete;
    Preprocessor& operator=(const Preprocessor&) = delete;

    /// The whole translation unit of `mainFile` as tokens, ending with one EndOfFile. Each call starts afresh
    /// (no macros carry over from an earlier call).
    std::vector<Token> preprocess(FileId mainFile);
    /// Files read (main file first, then includes in the order first entered), each once: for dependency
    /// output and module checks.
    const std::vector<FileId>& filesRead() const { return m_filesRead; }

    struct Impl;  // the state of one run (src/PreprocessorImpl.h)

private:
    SourceManager& m_sources;
    DiagnosticSink& m_diagnostics;
    PreprocessorOptions m_options;
    std::vector<FileId> m_filesRead;
};

}  // namespace facet::compiler
