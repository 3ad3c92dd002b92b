// Diagnostics: the one format every message has, notes, the error limit, and code names.
#include <gtest/gtest.h>

#include "facet/compiler/Diagnostics.h"

namespace facet::compiler {
namespace {

TEST(Diagnostics, FormatHasLocationCodeSourceLineAndCaret) {
    SourceManager sources;
    FileId file = sources.addFile("shaders/a.slang", "struct S {\n    float3 x\n};\n");
    DiagnosticSink sink;
    sink.report(DiagCode::MalformedNumber, SourceSpan{sources.locationOf(file, 15), 6}, "something is wrong")
        .note(SourceSpan{sources.locationOf(file, 0), 6}, "declared here");
    EXPECT_EQ(formatDiagnostics(sources, sink),
              "shaders/a.slang:2:5: error E0104: something is wrong\n"
              "        float3 x\n"
              "        ^~~~~~\n"
              "shaders/a.slang:1:1: note: declared here\n"
              "    struct S {\n"
              "    ^~~~~~\n");
    EXPECT_EQ(sink.errorCount(), 1u);
}

TEST(Diagnostics, ErrorLimitStopsOutput) {
    SourceManager sources;
    FileId file = sources.addFile("a.slang", "x");
    DiagnosticSink sink;
    for (int i = 0; i < 1000; ++i) sink.report(DiagCode::InvalidCharacter, {sources.locationOf(file, 0), 1}, "bad");
    EXPECT_EQ(sink.errorCount(), DiagnosticSink::kMaxErrors);
    ASSERT_EQ(sink.diagnostics().size(), DiagnosticSink::kMaxErrors + 1);
    EXPECT_EQ(sink.diagnostics().back().code, DiagCode::TooManyErrors);
}

TEST(Diagnostics, CodesAreNamedAndUnique) {
    EXPECT_EQ(diagCodeName(DiagCode::InvalidCharacter), "E0101");
    const auto& codes = allDiagCodes();
    for (size_t i = 1; i < codes.size(); ++i) EXPECT_LT(codes[i - 1], codes[i]) << "duplicate code number";
}

TEST(SourceManager, LocationsResolveAcrossFiles) {
    SourceManager sources;
    FileId a = sources.addFile("a", "one\ntwo\n");
    FileId b = sources.addFile("b", "x\n\nyz");
    PresumedLoc p = sources.presume(sources.locationOf(b, 4));
    ASSERT_NE(p.file, nullptr);
    EXPECT_EQ(p.file->path, "b");
    EXPECT_EQ(p.line, 3u);
    EXPECT_EQ(p.column, 2u);
    EXPECT_EQ(sources.lineText(sources.locationOf(a, 5)), "two");
    EXPECT_EQ(sources.presume(sources.locationOf(a, 8)).line, 3u);  // end of file
    EXPECT_EQ(sources.fileOf(SourceLoc{}), nullptr);
    EXPECT_FALSE(sources.loadFile("/nonexistent/file.slang").ok());
}

}  // namespace
}  // namespace facet::compiler
