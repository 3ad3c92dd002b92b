#include "FileCheck.h"

#include <algorithm>
#include <cctype>
#include <regex>
#include <string>
#include <vector>

namespace facet::run {

namespace {

enum class CheckKind { Plain, Next, Same, Not, Dag, Empty, Label };

struct CheckDirective {
    CheckKind kind = CheckKind::Plain;
    uint32_t line = 0;
    std::string text;  // the pattern as written, for messages
    std::regex pattern;
};

bool isPrefixCharacter(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; }

/// The pattern as a regex: literal text escaped, whitespace runs as [ \t]+, {{regex}} parts as written.
Result<std::regex> compilePattern(std::string_view text) {
    std::string regex;
    size_t i = 0;
    while (i < text.size()) {
        if (text.compare(i, 2, "{{") == 0) {
            size_t close = text.find("}}", i + 2);
            if (close == std::string_view::npos) return makeError("'{{' has no closing '}}'");
            regex += "(?:" + std::string(text.substr(i + 2, close - i - 2)) + ")";
            i = close + 2;
            continue;
        }
        if (text.compare(i, 2, "[[") == 0) return makeError("[[...]] variables are not supported by facet-run's FileCheck");
        char c = text[i];
        if (c == ' ' || c == '\t') {
            while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
            regex += "[ \\t]+";
            continue;
        }
        if (std::string_view("\\^$.|?*+()[]{}").find(c) != std::string_view::npos) regex += '\\';
        regex += c;
        ++i;
    }
    try {
        return std::regex(regex, std::regex::ECMAScript);
    } catch (const std::regex_error& error) {
        return makeError(std::string("the pattern is not a valid regular expression: ") + error.what());
    }
}

Result<std::vector<CheckDirective>> collectDirectives(std::string_view path, std::string_view source,
                                                      std::string_view prefix) {
    std::vector<CheckDirective> directives;
    uint32_t lineNumber = 0;
    size_t lineStart = 0;
    while (lineStart <= source.size()) {
        size_t lineEnd = source.find('\n', lineStart);
        if (lineEnd == std::string_view::npos) lineEnd = source.size();
        std::string_view line = source.substr(lineStart, lineEnd - lineStart);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        ++lineNumber;
        lineStart = lineEnd + 1;
        for (size_t at = line.find(prefix); at != std::string_view::npos; at = line.find(prefix, at + 1)) {
            if (at > 0 && isPrefixCharacter(line[at - 1])) continue;
            size_t after = at + prefix.size();
            CheckDirective directive;
            directive.line = lineNumber;
            std::string where = std::string(path) + ":" + std::to_string(lineNumber) + ":" + std::to_string(at + 1);
            if (after < line.size() && line[after] == ':') {
                ++after;
            } else if (after < line.size() && line[after] == '-') {
                size_t colon = line.find(':', after);
                std::string_view suffix =
                    colon == std::string_view::npos ? std::string_view() : line.substr(after + 1, colon - after - 1);
                if (suffix == "NEXT") directive.kind = CheckKind::Next;
                else if (suffix == "SAME") directive.kind = CheckKind::Same;
                else if (suffix == "NOT") directive.kind = CheckKind::Not;
                else if (suffix == "DAG") directive.kind = CheckKind::Dag;
                else if (suffix == "EMPTY") directive.kind = CheckKind::Empty;
                else if (suffix == "LABEL") directive.kind = CheckKind::Label;
                else if (colon != std::string_view::npos &&
                         std::all_of(suffix.begin(), suffix.end(), [](char c) { return isPrefixCharacter(c); }))
                    return makeError(where + ": error: unsupported FileCheck directive '" + std::string(prefix) + "-" +
                                     std::string(suffix) + ":' (supported: NEXT, SAME, NOT, DAG, EMPTY, LABEL)");
                else
                    continue;  // "CHECK-" in prose
                after = colon + 1;
            } else {
                continue;  // the prefix as a word of a comment, without ':'
            }
            std::string_view text = line.substr(after);
            while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
            while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
            if (text.empty() && directive.kind != CheckKind::Empty)
                return makeError(where + ": error: the FileCheck directive has an empty pattern");
            directive.text = std::string(text);
            Result<std::regex> pattern = compilePattern(text);
            if (!pattern.ok()) return makeError(where + ": error: " + pattern.error().message);
            directive.pattern = std::move(pattern.value());
            directives.push_back(std::move(directive));
            break;  // one directive per line, as FileCheck reads them
        }
    }
    if (directives.empty())
        return makeError(std::string(path) + ": error: filecheck-buffer=" + std::string(prefix) + " but the file has no '" +
                         std::string(prefix) + ":' lines");
    return directives;
}

/// The output's lines: [start, end) of each, without the newline.
struct Lines {
    std::vector<size_t> starts;
    explicit Lines(std::string_view text) {
        starts.push_back(0);
        for (size_t i = 0; i < text.size(); ++i)
            if (text[i] == '\n') starts.push_back(i + 1);
    }
    size_t lineOf(size_t offset) const {
        return size_t(std::upper_bound(starts.begin(), starts.end(), offset) - starts.begin()) - 1;
    }
};

struct Match {
    size_t begin = 0;
    size_t end = 0;
};

bool search(std::string_view text, size_t from, size_t to, const std::regex& pattern, Match& match) {
    std::match_results<std::string_view::const_iterator> found;
    auto flags = from > 0 ? std::regex_constants::match_prev_avail : std::regex_constants::match_default;
    if (!std::regex_search(text.begin() + long(from), text.begin() + long(to), found, pattern, flags)) return false;
    match.begin = from + size_t(found.position(0));
    match.end = match.begin + size_t(found.length(0));
    return true;
}

}  // namespace

Status fileCheck(std::string_view output, std::string_view path, std::string_view source, std::string_view prefix) {
    Result<std::vector<CheckDirective>> collected = collectDirectives(path, source, prefix);
    if (!collected.ok()) return collected.error();
    const std::vector<CheckDirective>& directives = collected.value();
    const Lines lines(output);
    auto lineEnd = [&](size_t line) {
        return line + 1 < lines.starts.size() ? lines.starts[line + 1] - 1 : output.size();
    };
    auto fail = [&](const CheckDirective& directive, const std::string& what) {
        return makeError(std::string(path) + ":" + std::to_string(directive.line) + ": error: " + std::string(prefix) +
                         " check failed: " + what + " '" + directive.text + "'\nthe output was:\n" + std::string(output));
    };
    size_t position = 0;  // where the next search starts: the end of the previous match
    bool matchedBefore = false;
    std::vector<const CheckDirective*> pendingNots;
    auto checkNots = [&](size_t upTo) -> Status {
        for (const CheckDirective* directive : pendingNots) {
            Match found;
            if (search(output, position, upTo, directive->pattern, found))
                return fail(*directive, "found the excluded pattern at output line " +
                                            std::to_string(lines.lineOf(found.begin) + 1) + ":");
        }
        pendingNots.clear();
        return {};
    };
    for (size_t d = 0; d < directives.size(); ++d) {
        const CheckDirective& directive = directives[d];
        Match found;
        switch (directive.kind) {
            case CheckKind::Not:
                pendingNots.push_back(&directive);
                continue;
            case CheckKind::Plain:
            case CheckKind::Label:
                if (!search(output, position, output.size(), directive.pattern, found))
                    return fail(directive, "no match for");
                break;
            case CheckKind::Next:
            case CheckKind::Empty: {
                if (!matchedBefore) return fail(directive, "a -NEXT or -EMPTY directive has no match before it:");
                size_t next = lines.lineOf(position) + 1;
                if (next >= lines.starts.size()) return fail(directive, "the output ends before the line of");
                size_t begin = lines.starts[next];
                size_t end = lineEnd(next);
                if (directive.kind == CheckKind::Empty) {
                    if (end != begin) return fail(directive, "the next line is not empty for");
                    found = {begin, end};
                } else if (!search(output, begin, end, directive.pattern, found)) {
                    return fail(directive, "the next line does not match");
                }
                break;
            }
            case CheckKind::Same: {
                if (!matchedBefore) return fail(directive, "a -SAME directive has no match before it:");
                if (!search(output, position, lineEnd(lines.lineOf(position)), directive.pattern, found))
                    return fail(directive, "the rest of the line does not match");
                break;
            }
            case CheckKind::Dag: {
                // A group of consecutive DAGs: each anywhere after the previous match; the group ends at the last.
                size_t groupEnd = position;
                size_t groupBegin = output.size();
                size_t last = d;
                while (last < directives.size() && directives[last].kind == CheckKind::Dag) {
                    if (!search(output, position, output.size(), directives[last].pattern, found))
                        return fail(directives[last], "no match for");
                    groupEnd = std::max(groupEnd, found.end);
                    groupBegin = std::min(groupBegin, found.begin);
                    ++last;
                }
                FACET_TRY(checkNots(groupBegin));
                position = groupEnd;
                matchedBefore = true;
                d = last - 1;
                continue;
            }
        }
        FACET_TRY(checkNots(found.begin));
        position = found.end;
        matchedBefore = true;
    }
    return checkNots(output.size());
}

}  // namespace facet::run
