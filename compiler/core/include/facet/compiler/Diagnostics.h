#pragma once
// Diagnostics are data: a code, a severity, a span, a message and notes. One formatter prints them as
//   file:line:col: error E0102: message
//     <the source line>
//     ^~~~
// followed by each note in the same form. Codes are listed by phase in the .def files included below; every
// code has a test in tests/diagnostics (one file per code, with its expected output).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "facet/compiler/SourceManager.h"

namespace facet::compiler {

enum class Severity : uint8_t { Note, Warning, Error };

/// X(Name, number, severity, one-line summary): E01xx lexing and preprocessing, E02xx parsing, E03xx names
/// and types, E04xx generics, interfaces and extensions, E05xx modules, E09xx limits and internal errors.
enum class DiagCode : uint16_t {
#define FACET_DIAG(name, number, severity, summary) name = number,
#include "facet/compiler/diagnostics/CoreDiagnostics.def"
#include "facet/compiler/diagnostics/LexDiagnostics.def"
#include "facet/compiler/diagnostics/ParseDiagnostics.def"
#include "facet/compiler/diagnostics/SemaDiagnostics.def"
#undef FACET_DIAG
};

/// "E0102" for a code.
std::string diagCodeName(DiagCode code);
Severity defaultSeverity(DiagCode code);
std::string_view diagSummary(DiagCode code);
/// Every code, in numeric order (for the test that checks each has a test file).
const std::vector<DiagCode>& allDiagCodes();

struct DiagnosticNote {
    SourceSpan span;
    std::string message;
};

struct Diagnostic {
    DiagCode code{};
    Severity severity = Severity::Error;
    SourceSpan span;
    std::string message;
    std::vector<DiagnosticNote> notes;

    Diagnostic& note(SourceSpan at, std::string text) {
        notes.push_back({at, std::move(text)});
        return *this;
    }
};

/// Collects the diagnostics of one compilation. Errors are recovered from by the phases; after
/// kMaxErrors errors the sink records one last "too many errors" diagnostic and ignores the rest, so a
/// pathological input cannot produce unbounded output.
/// Which warnings a sink keeps, and which it records as errors (facetc's -warnings-disable and
/// -warnings-as-errors). Codes by number (319 for E0319).
struct WarningControl {
    bool allAsErrors = false;
    std::vector<uint16_t> asErrors;
    std::vector<uint16_t> disabled;
};

class DiagnosticSink {
public:
    static constexpr size_t kMaxErrors = 100;

    void setWarningControl(WarningControl control) { m_warnings = std::move(control); }

    /// Records a diagnostic with the code's default severity; returns it so notes can be added.
    Diagnostic& report(DiagCode code, SourceSpan span, std::string message);
    size_t errorCount() const { return m_errorCount; }
    bool hasErrors() const { return m_errorCount > 0; }
    const std::vector<Diagnostic>& diagnostics() const { return m_diagnostics; }
    void clear();

private:
    std::vector<Diagnostic> m_diagnostics;
    Diagnostic m_discarded;  // what report() returns once the limit is reached, and for a disabled warning
    WarningControl m_warnings;
    size_t m_errorCount = 0;
    bool m_limitReported = false;
};

/// Formats one diagnostic with its source line, caret and notes.
std::string formatDiagnostic(const SourceManager& sources, const Diagnostic& diagnostic);
/// Formats all of them, in the order reported.
std::string formatDiagnostics(const SourceManager& sources, const DiagnosticSink& sink);

}  // namespace facet::compiler
