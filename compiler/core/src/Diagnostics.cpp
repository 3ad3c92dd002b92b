#include "facet/compiler/Diagnostics.h"

#include <algorithm>
#include <cstdio>

namespace facet::compiler {

namespace {

struct CodeInfo {
    DiagCode code;
    Severity severity;
    std::string_view summary;
};

const std::vector<CodeInfo>& codeTable() {
    static const std::vector<CodeInfo> table = [] {
        std::vector<CodeInfo> t = {
#define FACET_DIAG(name, number, severity, summary) {DiagCode::name, severity, summary},
#include "facet/compiler/diagnostics/CoreDiagnostics.def"
#include "facet/compiler/diagnostics/LexDiagnostics.def"
#include "facet/compiler/diagnostics/ParseDiagnostics.def"
#include "facet/compiler/diagnostics/SemaDiagnostics.def"
#undef FACET_DIAG
        };
        std::sort(t.begin(), t.end(), [](const CodeInfo& a, const CodeInfo& b) { return a.code < b.code; });
        return t;
    }();
    return table;
}

const CodeInfo* find(DiagCode code) {
    const auto& table = codeTable();
    auto it = std::lower_bound(table.begin(), table.end(), code,
                               [](const CodeInfo& info, DiagCode c) { return info.code < c; });
    return it != table.end() && it->code == code ? &*it : nullptr;
}

const char* severityName(Severity severity) {
    switch (severity) {
        case Severity::Note: return "note";
        case Severity::Warning: return "warning";
        case Severity::Error: return "error";
    }
    return "error";
}

/// "file:line:col: " (or "<unknown>: " without a location), the text, then the source line and a caret.
void formatOne(std::string& out, const SourceManager& sources, SourceSpan span, const std::string& head,
               const std::string& message) {
    PresumedLoc where = sources.presume(span.begin);
    if (where.file) {
        out += where.file->path + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) + ": ";
    } else {
        out += "<unknown>: ";
    }
    out += head + ": " + message + "\n";
    if (!where.file) return;
    std::string_view line = sources.lineText(span.begin);
    out += "    ";
    out += line;
    out += "\n    ";
    // Tabs in the prefix stay tabs so the caret lines up under the same column in a terminal.
    for (uint32_t i = 1; i < where.column && i - 1 < line.size(); ++i) out += line[i - 1] == '\t' ? '\t' : ' ';
    out += '^';
    uint32_t available = line.size() >= where.column ? uint32_t(line.size() - where.column) : 0;
    for (uint32_t i = 1; i < std::min(span.length, available + 1); ++i) out += '~';
    out += "\n";
}

}  // namespace

std::string diagCodeName(DiagCode code) {
    char name[8];
    std::snprintf(name, sizeof(name), "E%04u", unsigned(code));
    return name;
}

Severity defaultSeverity(DiagCode code) {
    const CodeInfo* info = find(code);
    return info ? info->severity : Severity::Error;
}

std::string_view diagSummary(DiagCode code) {
    const CodeInfo* info = find(code);
    return info ? info->summary : std::string_view("unknown diagnostic");
}

const std::vector<DiagCode>& allDiagCodes() {
    static const std::vector<DiagCode> codes = [] {
        std::vector<DiagCode> c;
        for (const CodeInfo& info : codeTable()) c.push_back(info.code);
        return c;
    }();
    return codes;
}

Diagnostic& DiagnosticSink::report(DiagCode code, SourceSpan span, std::string message) {
    Severity severity = defaultSeverity(code);
    if (severity == Severity::Warning) {
        auto listed = [code](const std::vector<uint16_t>& codes) {
            return std::find(codes.begin(), codes.end(), uint16_t(code)) != codes.end();
        };
        if (listed(m_warnings.disabled)) {
            m_discarded = Diagnostic{};
            return m_discarded;
        }
        if (m_warnings.allAsErrors || listed(m_warnings.asErrors)) severity = Severity::Error;
    }
    if (severity == Severity::Error) {
        if (m_errorCount >= kMaxErrors) {
            if (!m_limitReported) {
                m_limitReported = true;
                m_diagnostics.push_back({DiagCode::TooManyErrors, Severity::Error, span,
                                         "too many errors (" + std::to_string(kMaxErrors) +
                                             "); the rest are not reported",
                                         {}});
            }
            m_discarded = Diagnostic{};
            return m_discarded;
        }
        ++m_errorCount;
    }
    m_diagnostics.push_back({code, severity, span, std::move(message), {}});
    return m_diagnostics.back();
}

void DiagnosticSink::clear() {
    m_diagnostics.clear();
    m_errorCount = 0;
    m_limitReported = false;
}

std::string formatDiagnostic(const SourceManager& sources, const Diagnostic& d) {
    std::string out;
    formatOne(out, sources, d.span, std::string(severityName(d.severity)) + " " + diagCodeName(d.code), d.message);
    for (const DiagnosticNote& note : d.notes) formatOne(out, sources, note.span, "note", note.message);
    return out;
}

std::string formatDiagnostics(const SourceManager& sources, const DiagnosticSink& sink) {
    std::string out;
    for (const Diagnostic& d : sink.diagnostics()) out += formatDiagnostic(sources, d);
    return out;
}

}  // namespace facet::compiler
