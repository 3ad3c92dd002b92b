// The operators of macro bodies and the builtin macros: '#' (stringizing), '##' (pasting, whose result must
// spell exactly one token under the lexer's rules, else E0118 and both operands stay), and __LINE__,
// __FILE__ and __COUNTER__. Their texts live in the SourceManager (interned: one copy per distinct text).
#include <algorithm>
#include <optional>

#include "PreprocessorImpl.h"

namespace facet::compiler {

namespace {

bool isIdentStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isIdentChar(char c) { return isIdentStart(c) || isDigit(c); }
bool isHexDigit(char c) { return isDigit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }

/// The kind of a number spelling under the lexer's rules, or nothing if it is not one number.
std::optional<TokenKind> numberKind(std::string_view s) {
    size_t i = 0;
    auto skip = [&](bool (*pred)(char)) {
        size_t start = i;
        while (i < s.size() && pred(s[i])) ++i;
        return i - start;
    };
    auto isIntSuffix = [](char c) { return c == 'u' || c == 'U' || c == 'l' || c == 'L'; };
    if (s.size() > 1 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
        i = 2;
        if (skip(isHexDigit) == 0) return std::nullopt;
        while (i < s.size() && isIntSuffix(s[i])) ++i;
        return i == s.size() ? std::optional(TokenKind::IntegerLiteral) : std::nullopt;
    }
    bool isFloat = false;
    skip(isDigit);
    if (i < s.size() && s[i] == '.') {
        isFloat = true;
        ++i;
        skip(isDigit);
    }
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        if (skip(isDigit) == 0) return std::nullopt;
        isFloat = true;
    }
    if (i < s.size()) {
        char c = s[i];
        bool floatSuffix = c == 'f' || c == 'F' || c == 'h' || c == 'H';
        if (!isFloat && floatSuffix) {
            isFloat = true;
            ++i;
        } else if (isFloat) {
            if (floatSuffix || c == 'l' || c == 'L') ++i;
        } else {
            while (i < s.size() && isIntSuffix(s[i])) ++i;
        }
    }
    if (i != s.size()) return std::nullopt;
    return isFloat ? TokenKind::FloatLiteral : TokenKind::IntegerLiteral;
}

/// The kind of the single token `s` spells, or nothing when it spells none or several (for ##).
std::optional<TokenKind> singleTokenKind(std::string_view s) {
    if (s.empty()) return std::nullopt;
    const char c = s[0];
    if (isIdentStart(c))
        return std::all_of(s.begin(), s.end(), isIdentChar) ? std::optional(TokenKind::Identifier) : std::nullopt;
    if (isDigit(c) || (c == '.' && s.size() > 1 && isDigit(s[1]))) return numberKind(s);
    if (c == '"' || c == '\'') {
        for (size_t i = 1; i < s.size(); ++i) {
            if (s[i] == '\\') ++i;
            else if (s[i] == '\n') return std::nullopt;
            else if (s[i] == c) {
                if (i + 1 != s.size()) return std::nullopt;
                return c == '"' ? TokenKind::StringLiteral : TokenKind::CharLiteral;
            }
        }
        return std::nullopt;
    }
    static const std::pair<std::string_view, TokenKind> kPunctuators[] = {
#define FACET_PP_PUNCTUATOR(name, spelling) {spelling, TokenKind::name},
        FACET_PUNCTUATORS(FACET_PP_PUNCTUATOR)
#undef FACET_PP_PUNCTUATOR
    };
    for (const auto& [spelling, kind] : kPunctuators)
        if (spelling == s) return kind;
    return std::nullopt;
}

bool isPlacemarker(const Token& t) { return t.kind == TokenKind::Invalid && t.text.empty(); }

}  // namespace

Token Preprocessor::Impl::expandBuiltin(const pp::Macro& macro, const Token& name) {
    Token t = name;
    t.flags = uint8_t((name.flags & pp::kSpaceFlags) | kFromMacroExpansion);
    switch (macro.builtin) {
        case pp::Builtin::Line:
            t.kind = TokenKind::IntegerLiteral;
            t.text = intern(std::to_string(sources.presume(name.loc).line));
            break;
        case pp::Builtin::File: {
            const SourceFile* file = sources.fileOf(name.loc);
            std::string text = "\"";
            for (char c : file ? std::string_view(file->path) : std::string_view()) {
                if (c == '"' || c == '\\') text += '\\';
                text += c;
            }
            text += '"';
            t.kind = TokenKind::StringLiteral;
            t.text = intern(text);
            break;
        }
        case pp::Builtin::Counter:
            t.kind = TokenKind::IntegerLiteral;
            t.text = intern(std::to_string(counter++));
            break;
        case pp::Builtin::None: break;
    }
    return t;
}

void Preprocessor::Impl::pasteTokens(const pp::Macro& macro, const Token& name, std::vector<Token>& tokens) {
    size_t w = 0;
    std::string text;
    for (size_t r = 0; r < tokens.size(); ++r) {
        Token t = tokens[r];
        if (!(t.flags & pp::kPasteOperator)) {
            tokens[w++] = t;
            continue;
        }
        t.flags &= uint8_t(~pp::kPasteOperator);
        if (w == 0 || r + 1 >= tokens.size()) {  // only after an elided `, ## __VA_ARGS__`
            tokens[w++] = t;
            continue;
        }
        Token rhs = tokens[++r];
        rhs.flags &= uint8_t(~pp::kPasteOperator);
        Token& lhs = tokens[w - 1];
        if (isPlacemarker(rhs)) continue;
        if (isPlacemarker(lhs)) {
            const uint8_t space = lhs.flags & pp::kSpaceFlags;
            lhs = rhs;
            lhs.flags = uint8_t((lhs.flags & ~pp::kSpaceFlags) | space);
            continue;
        }
        text.assign(lhs.text);
        text += rhs.text;
        std::optional<TokenKind> kind = singleTokenKind(text);
        if (!kind) {
            Diagnostic& d = diagnostics.report(DiagCode::InvalidPaste, name.span(),
                                               "pasting " + pp::quoted(lhs) + " and " + pp::quoted(rhs) +
                                                   " does not give a valid token");
            reportDefinition(d, macro);
            tokens[w++] = rhs;  // both stay, as separate tokens
            continue;
        }
        Token pasted;
        pasted.kind = *kind;
        pasted.text = intern(text);
        pasted.loc = name.loc;
        pasted.flags = uint8_t((lhs.flags & pp::kSpaceFlags) | kFromMacroExpansion);
        lhs = pasted;
    }
    tokens.resize(w);
    tokens.erase(std::remove_if(tokens.begin(), tokens.end(), isPlacemarker), tokens.end());
}

Token Preprocessor::Impl::stringize(const Token* begin, const Token* end, const Token& site, uint8_t spaceFlags) {
    std::string text = "\"";
    for (const Token* t = begin; t != end; ++t) {
        if (t != begin && (t->flags & pp::kSpaceFlags)) text += ' ';
        if (t->is(TokenKind::StringLiteral) || t->is(TokenKind::CharLiteral)) {
            for (char c : t->text) {
                if (c == '"' || c == '\\') text += '\\';
                text += c;
            }
        } else {
            text += t->text;
        }
    }
    text += '"';
    Token result;
    result.kind = TokenKind::StringLiteral;
    result.text = intern(text);
    result.loc = site.loc;
    result.flags = uint8_t(spaceFlags | kFromMacroExpansion);
    return result;
}

}  // namespace facet::compiler
