#pragma once
// The preprocessor's state for one run, shared by its source files (not installed):
//   Preprocessor.cpp             the run, the file stack, reading lines, directive dispatch, #error/#line/#pragma
//   PreprocessorConditionals.cpp #if/#ifdef/#ifndef/#elif/#else/#endif and skipping groups
//   PreprocessorExpression.cpp   evaluating #if expressions
//   PreprocessorMacros.cpp       #define and #undef
//   PreprocessorExpansion.cpp    macro expansion: contexts, reading, invocations, arguments, substitution
//   PreprocessorOperators.cpp    # and ## in macro bodies, and the builtin macros
//   PreprocessorIncludes.cpp     #include: search, pragma once, include guards
//
// Token sources form a stack: the files (each with its own lexer) at the bottom, macro contexts above. A
// context is a list of tokens to read before anything below it; a macro's context disables the macro while
// it is live. Reading never goes below a "floor" (a context count): expanding an argument or a directive's
// line pushes its tokens and reads with the floor just above, so that expansion cannot run past them.
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "facet/compiler/Lexer.h"
#include "facet/compiler/Preprocessor.h"

namespace facet::compiler {
namespace pp {

// Flags of Token.h's free high bits that only the preprocessor uses; preprocess() clears them on output.
constexpr uint8_t kPainted = 1 << 5;        // a macro name that must never be expanded (read while its macro was disabled)
constexpr uint8_t kPasteOperator = 1 << 6;  // a '##' of a macro body (a '##' that came from an argument is an ordinary token)
constexpr uint8_t kIncludeEnd = 1 << 7;     // on EndOfFile: the end of an included file, not of the translation unit
constexpr uint8_t kPrivateFlags = kPainted | kPasteOperator | kIncludeEnd;
constexpr uint8_t kSpaceFlags = uint8_t(kAtStartOfLine) | uint8_t(kPrecededBySpace);
static_assert(((uint8_t(kAtStartOfLine) | uint8_t(kPrecededBySpace) | uint8_t(kFromMacroExpansion)) & kPrivateFlags) == 0,
              "the preprocessor's private token flags overlap Token.h's");

enum class Builtin : uint8_t { None, Line, File, Counter };

struct Macro {
    std::string_view name;
    SourceLoc nameLoc;  // invalid for builtins
    bool functionLike = false;
    bool variadic = false;  // the last parameter is __VA_ARGS__
    bool hasPaste = false;  // the body has a '##' operator
    bool disabled = false;  // being expanded (its context is live)
    Builtin builtin = Builtin::None;
    std::vector<std::string_view> params;
    std::vector<Token> body;
    std::vector<int32_t> paramOf;  // per body token: its parameter index, or -1
};

struct Conditional {
    SourceSpan span;              // '#' through the directive name, for messages
    std::string_view directive;   // "if", "ifdef" or "ifndef"
    bool taken = false;           // some group of this chain was taken (or can no longer be)
    bool seenElse = false;
    SourceSpan elseSpan;
};

enum class GuardState : uint8_t { Start, InGuard, AfterGuard, NotGuard };

struct FileState {
    FileState(const SourceManager& sources, FileId file) : id(file), lexer(sources, file, lexSink) {}
    FileId id;
    DiagnosticSink lexSink;  // the lexer reports here; the preprocessor forwards or drops (skipped groups)
    Lexer lexer;
    Token lookahead;  // the first token of the next line, read when a directive line ended
    bool hasLookahead = false;
    bool pendingPop = false;  // its end was returned: the next read pops it
    bool ended = false;
    size_t condBase = 0;  // conditionals open when the file was entered
    // Include-guard detection: the file is `#ifndef G`, `#define G`, ..., `#endif` and nothing else.
    GuardState guard = GuardState::Start;
    std::string_view guardName;
};

struct Context {
    std::vector<Token> tokens;
    size_t pos = 0;
    Macro* macro = nullptr;  // disabled while this context is live; nullptr for arguments and pushed-back tokens
};

/// A function-like macro invocation's arguments: argument i is tokens[starts[i], starts[i + 1]).
struct Arguments {
    std::vector<Token> tokens;
    std::vector<uint32_t> starts;
    std::vector<std::vector<Token>> expanded;  // filled on first use
    std::vector<bool> isExpanded;
    size_t count() const { return starts.empty() ? 0 : starts.size() - 1; }
    const Token* begin(size_t i) const { return tokens.data() + starts[i]; }
    const Token* end(size_t i) const { return tokens.data() + starts[i + 1]; }
    bool empty(size_t i) const { return starts[i] == starts[i + 1]; }
};

enum class Directive : uint8_t {
    Unknown, Define, Undef, Include, If, Ifdef, Ifndef, Elif, Else, Endif, Error, Warning, Line, Pragma
};
Directive directiveKind(std::string_view name);

/// Drops the lexer's diagnostics while it lives (skipped groups, free-text lines); `set` switches in between.
class QuietLex {
public:
    explicit QuietLex(bool& flag) : m_flag(flag), m_saved(flag) { flag = true; }
    ~QuietLex() { m_flag = m_saved; }
    QuietLex(const QuietLex&) = delete;
    QuietLex& operator=(const QuietLex&) = delete;
    void set(bool quiet) { m_flag = quiet || m_saved; }

private:
    bool& m_flag;
    bool m_saved;
};

/// Spellings joined as written: one space where white space separated two tokens.
std::string spell(const Token* begin, const Token* end);
/// "'x'" for messages, or "end of line" for EndOfFile.
std::string quoted(const Token& token);

}  // namespace pp

struct Preprocessor::Impl {
    Impl(SourceManager& sources, DiagnosticSink& diagnostics, const PreprocessorOptions& options);

    std::vector<Token> run(FileId mainFile);

    // --- files and lines (Preprocessor.cpp)
    void pushFile(FileId id, bool record);
    void runDirectivesOnly(std::string path, std::string text);
    Token readFileToken();
    Token lexNext(pp::FileState& file);
    /// The next token of the current directive line, or false at its end (the token after it is kept).
    bool nextOnLine(pp::FileState& file, Token& token);
    void readLine(pp::FileState& file, std::vector<Token>& line);
    void skipLine(pp::FileState& file);
    void flushLexDiagnostics(pp::FileState& file);
    void handleDirective(pp::FileState& file, const Token& hash);
    void handleMessage(pp::FileState& file, const Token& hash, const Token& name, bool isError);
    void handleLine(pp::FileState& file, const Token& name);
    void handlePragma(pp::FileState& file, const Token& name);
    void warnExtraTokens(const std::vector<Token>& line, size_t from, std::string_view directive);
    void endOfFile(pp::FileState& file);
    SourceSpan directiveSpan(const Token& hash, const Token& name) const;

    // --- conditionals (PreprocessorConditionals.cpp)
    void handleIf(pp::FileState& file, const Token& hash, const Token& name, pp::Directive kind);
    void handleElse(pp::FileState& file, const Token& hash, const Token& name, pp::Directive kind);
    void handleEndif(pp::FileState& file, const Token& hash, const Token& name);
    bool ifdefValue(const Token& name, const std::vector<Token>& line, bool wantDefined);
    void skipGroup(pp::FileState& file);
    void conditionalPopped(pp::FileState& file);

    // --- #if expressions (PreprocessorExpression.cpp)
    bool evaluateCondition(const Token& name, const std::vector<Token>& line);

    // --- macros (PreprocessorMacros.cpp)
    void handleDefine(pp::FileState& file, const Token& name);
    void handleUndef(pp::FileState& file, const Token& name);
    void defineBuiltin(std::string_view name, pp::Builtin kind);
    void defineMacro(pp::Macro macro);
    pp::Macro* findMacro(std::string_view name) const {
        if (macros.empty()) return nullptr;
        auto it = macros.find(name);
        return it == macros.end() ? nullptr : it->second;
    }
    bool isDefined(std::string_view name) const { return findMacro(name) != nullptr; }

    // --- expansion (PreprocessorExpansion.cpp)
    bool nextUnexpanded(Token& token, size_t floor);
    bool nextExpanded(Token& token, size_t floor);
    bool expandMacro(pp::Macro& macro, Token& name, size_t floor);
    bool collectArguments(const pp::Macro& macro, const Token& name, size_t floor, pp::Arguments& args);
    const std::vector<Token>& expandedArgument(pp::Arguments& args, size_t index);
    bool substitute(const pp::Macro& macro, const Token& name, pp::Arguments* args, std::vector<Token>& out);
    void pasteTokens(const pp::Macro& macro, const Token& name, std::vector<Token>& tokens);
    Token stringize(const Token* begin, const Token* end, const Token& site, uint8_t spaceFlags);
    Token expandBuiltin(const pp::Macro& macro, const Token& name);
    /// Expands a directive's line (to the end of the line only); with `keepDefined`, the operand of
    /// `defined` stays unexpanded.
    void expandLine(const std::vector<Token>& line, std::vector<Token>& out, bool keepDefined);
    void pushContext(std::vector<Token> tokens, pp::Macro* macro);
    void pushBack(const Token& token);
    void popContext();
    std::vector<Token> takeVector();
    void recycle(std::vector<Token>&& tokens);
    bool chargeTokens(size_t count, const Token& site);
    /// Adds a note at the macro's definition: "in the expansion of macro 'M', defined here", or with
    /// `invocation` "macro 'M' is defined here".
    void reportDefinition(Diagnostic& diagnostic, const pp::Macro& macro, bool invocation = false);
    std::string_view intern(std::string_view text);

    // --- includes (PreprocessorIncludes.cpp)
    void handleInclude(pp::FileState& file, const Token& hash, const Token& name);
    bool includeName(const std::vector<Token>& line, std::string& fileName, bool& angled, size_t& consumed);
    std::optional<FileId> resolveInclude(const std::string& fileName, bool angled, const pp::FileState& from,
                                         SourceSpan at);
    std::optional<FileId> tryLoad(const std::string& path, SourceSpan at);

    SourceManager& sources;
    DiagnosticSink& diagnostics;
    const PreprocessorOptions& options;

    std::vector<std::unique_ptr<pp::FileState>> files;
    std::vector<FileId> filesRead;
    std::unordered_set<FileId> filesReadSet;
    std::unordered_set<FileId> onceFiles;
    std::unordered_map<FileId, std::string_view> includeGuards;
    std::unordered_map<std::string, std::optional<FileId>> loadedPaths;
    uint32_t includesEntered = 0;
    bool includeLimitReported = false;
    bool includeDepthReported = false;
    bool quietLex = false;  // drop the lexer's diagnostics (skipped groups, message and pragma lines)

    std::vector<pp::Conditional> conditionals;

    std::deque<pp::Macro> macroArena;  // stable addresses: a macro #undef'd during its expansion stays valid
    std::unordered_map<std::string_view, pp::Macro*> macros;

    std::vector<pp::Context> contexts;
    std::vector<std::vector<Token>> vectorPool;
    std::vector<std::unique_ptr<pp::Arguments>> argumentPool;  // reused by invocations (they nest)
    uint32_t macroContexts = 0;  // live contexts of macros
    uint32_t argumentDepth = 0;  // nested argument pre-expansions
    uint64_t expandedTokens = 0;
    bool tokenLimitHit = false;  // E0192 reported: nothing more is expanded
    // The current top-level expansion (a macro used where no other expansion was in progress).
    uint64_t expansionStart = 0;  // expandedTokens when it began
    Token expansionSite;          // its macro name
    bool expansionAborted = false;  // E0195 reported: nothing more of it is expanded
    bool depthLimitReported = false;
    uint32_t counter = 0;
    std::unordered_set<std::string_view> interned;  // views of storeText'd texts
    std::vector<Token> line;  // the current directive's tokens (reused)
};

}  // namespace facet::compiler
