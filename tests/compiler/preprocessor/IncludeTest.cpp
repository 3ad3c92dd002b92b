// #include: search order, "file" and <file>, computed includes, #pragma once, include guards, files read,
// locations in included files, conditionals and invocations at file ends, and the include diagnostics.
#include <algorithm>

#include "PreprocessorTestUtil.h"

namespace facet::compiler::testing {
namespace {

TEST(PreprocessorIncludes, QuotedSearchesTheIncludingFilesFolderFirst) {
    TempDir dir;
    std::string main = dir.write("main.slang", "#include \"sub/a.slang\"\n");
    dir.write("sub/a.slang", "#include \"b.slang\"\n");
    dir.write("b.slang", "wrong\n");      // next to main, not next to a
    dir.write("sub/b.slang", "right\n");  // next to a
    auto r = preprocessFile(main);
    EXPECT_EQ(r->text(), "right");
    EXPECT_EQ(r->messages(), "");
}

TEST(PreprocessorIncludes, SearchOrder) {
    TempDir dir;
    std::string main = dir.write("main.slang", "#include \"x.slang\"\n#include <x.slang>\n#include <y.slang>\n");
    dir.write("x.slang", "local\n");
    dir.write("p1/x.slang", "p1_x\n");
    dir.write("p2/x.slang", "p2_x\n");
    dir.write("p2/y.slang", "p2_y\n");
    PreprocessorOptions options;
    options.includePaths = {(dir.path() / "p1").string(), (dir.path() / "p2").string()};
    auto r = preprocessFile(main, options);
    // "x" finds the local file first; <x> skips the including folder and takes the first path; <y> the second.
    EXPECT_EQ(r->text(), "local p1_x p2_y");
    EXPECT_EQ(r->messages(), "");
    dir.write("main2.slang", "#include \"only_in_p2.slang\"\n");
    dir.write("p2/only_in_p2.slang", "found\n");
    auto q = preprocessFile((dir.path() / "main2.slang").string(), options);
    EXPECT_EQ(q->text(), "found");  // "file" falls back to the include paths
}

TEST(PreprocessorIncludes, NotFoundNamesThePathsTried) {
    TempDir dir;
    std::string main = dir.write("main.slang", "#include \"missing.slang\"\n#include <gone.slang>\nafter\n");
    PreprocessorOptions options;
    options.includePaths = {(dir.path() / "inc").string()};
    auto r = preprocessFile(main, options);
    EXPECT_EQ(r->text(), "after");
    ASSERT_EQ(r->codes(), std::vector<DiagCode>(2, DiagCode::IncludeNotFound));
    EXPECT_EQ(r->message(0), "cannot find include file \"missing.slang\"; searched " +
                                 (dir.path() / "missing.slang").string() + ", " +
                                 (dir.path() / "inc" / "missing.slang").string());
    EXPECT_EQ(r->message(1), "cannot find include file <gone.slang>; searched " +
                                 (dir.path() / "inc" / "gone.slang").string());
    EXPECT_EQ(r->where(r->diagnostics.diagnostics()[0].span.begin), main + ":1:1");
    EXPECT_EQ(r->diagnostics.diagnostics()[0].span.length, 8u);  // "#include"
    auto none = preprocessText("#include <x.slang>\n");
    EXPECT_EQ(none->message(0), "cannot find include file <x.slang>: no include paths are set");
}

TEST(PreprocessorIncludes, ADirectoryIsNotAFile) {
    TempDir dir;
    std::string main = dir.write("main.slang", "#include \"d\"\n");
    std::filesystem::create_directories(dir.path() / "d");
    auto r = preprocessFile(main);
    EXPECT_EQ(r->codes(), std::vector<DiagCode>{DiagCode::IncludeNotFound});
}

TEST(PreprocessorIncludes, TokensAndLocationsOfIncludedFiles) {
    TempDir dir;
    std::string main = dir.write("main.slang", "before\n#include \"a.slang\"\nafter A\n");
    std::string a = dir.write("a.slang", "#define A from_a\n  inside\n");
    auto r = preprocessFile(main);
    EXPECT_EQ(r->text(), "before inside after from_a");
    EXPECT_EQ(r->where(r->token("inside").loc), a + ":2:3");
    EXPECT_EQ(r->where(r->token("after").loc), main + ":3:1");
    EXPECT_EQ(r->where(r->token("from_a").loc), main + ":3:7");
    EXPECT_EQ(r->where(r->tokens.back().loc), main + ":4:1");  // the one EndOfFile is the main file's
    EXPECT_EQ(std::count_if(r->tokens.begin(), r->tokens.end(),
                            [](const Token& t) { return t.kind == TokenKind::EndOfFile; }),
              1);
}

TEST(PreprocessorIncludes, PragmaOnceByFileIdentity) {
    TempDir dir;
    std::string main =
        dir.write("main.slang", "#include \"a.slang\"\n#include \"./a.slang\"\n#include \"sub/../a.slang\"\nend\n");
    dir.write("a.slang", "#pragma once\nA\n");
    std::filesystem::create_directories(dir.path() / "sub");
    auto r = preprocessFile(main);
    EXPECT_EQ(r->text(), "A end");
    EXPECT_EQ(r->messages(), "");
    dir.write("b.slang", "B\n");
    std::string twice = dir.write("twice.slang", "#include \"b.slang\"\n#include \"b.slang\"\n");
    EXPECT_EQ(preprocessFile(twice)->text(), "B B");  // no pragma once, no guard: included twice
}

TEST(PreprocessorIncludes, IncludeGuards) {
    TempDir dir;
    dir.write("g.slang", "// a guarded file\n#ifndef G_H\n#define G_H\nbody\n#endif // G_H\n");
    std::string main = dir.write("main.slang",
                                 "#include \"g.slang\"\n#include \"g.slang\"\n#undef G_H\n#include \"g.slang\"\n");
    auto r = preprocessFile(main);
    EXPECT_EQ(r->text(), "body body");  // once while G_H is defined, again after #undef
    // Not a guard: something after the #endif; the #ifndef's #else.
    dir.write("n1.slang", "#ifndef N1\n#define N1\nn1\n#endif\ntail\n");
    dir.write("n2.slang", "#ifndef N2\n#define N2\nn2\n#else\nelse\n#endif\n");
    std::string other = dir.write("other.slang", "#include \"n1.slang\"\n#include \"n1.slang\"\n"
                                                 "#include \"n2.slang\"\n#include \"n2.slang\"\n");
    EXPECT_EQ(preprocessFile(other)->text(), "n1 tail tail n2 else");
}

TEST(PreprocessorIncludes, FilesReadInOrderOnce) {
    TempDir dir;
    std::string main = dir.write("main.slang", "#include \"a.slang\"\n#include \"b.slang\"\n#include \"a.slang\"\n");
    std::string a = dir.write("a.slang", "#include \"c.slang\"\n");
    std::string b = dir.write("b.slang", "b\n");
    std::string c = dir.write("c.slang", "c\n");
    auto r = preprocessFile(main);
    std::vector<std::string> paths;
    for (FileId id : r->filesRead) paths.push_back(r->sources.file(id).path);
    EXPECT_EQ(paths, (std::vector<std::string>{main, a, c, b}));
}

TEST(PreprocessorIncludes, ComputedIncludes) {
    TempDir dir;
    std::string main = dir.write("main.slang",
                                 "#define HDR \"a.slang\"\n#define ANGLED <b.slang>\n#define NAME(x) #x\n"
                                 "#include HDR\n#include ANGLED\n#include NAME(c.slang)\n");
    dir.write("a.slang", "a\n");
    dir.write("inc/b.slang", "b\n");
    dir.write("c.slang", "c\n");
    PreprocessorOptions options;
    options.includePaths = {(dir.path() / "inc").string()};
    auto r = preprocessFile(main, options);
    EXPECT_EQ(r->text(), "a b c");
    EXPECT_EQ(r->messages(), "");
}

TEST(PreprocessorIncludes, MalformedInclude) {
    auto r = preprocessText("#include\n#include foo\n#include \"\"\n#include <a.slang\n#include \"open\nx\n");
    EXPECT_EQ(r->text(), "x");
    ASSERT_EQ(r->codes(), std::vector<DiagCode>(5, DiagCode::MalformedInclude)) << r->messages();
    EXPECT_EQ(r->message(0), "#include expects \"file\" or <file>");
    EXPECT_EQ(r->where(r->diagnostics.diagnostics()[1].span.begin), "t.slang:2:10");
    EXPECT_EQ(r->message(2), "empty file name in #include");
}

TEST(PreprocessorIncludes, ExtraTokensWarn) {
    TempDir dir;
    std::string main = dir.write("main.slang", "#include \"a.slang\" junk\n");
    dir.write("a.slang", "a\n");
    auto r = preprocessFile(main);
    EXPECT_EQ(r->text(), "a");
    ASSERT_EQ(r->codes(), std::vector<DiagCode>{DiagCode::ExtraDirectiveTokens});
    EXPECT_EQ(r->message(0), "extra tokens at the end of #include are ignored");
}

TEST(PreprocessorIncludes, ConditionalsDoNotCrossFiles) {
    TempDir dir;
    std::string main = dir.write("main.slang", "#if 1\n#include \"a.slang\"\nmain\n#endif\n#endif\n");
    std::string a = dir.write("a.slang", "#if 1\nin_a\n#endif\n#endif\n#ifdef X\n");
    auto r = preprocessFile(main);
    EXPECT_EQ(r->text(), "in_a main");
    ASSERT_EQ(r->codes(), (std::vector<DiagCode>{DiagCode::UnmatchedConditional, DiagCode::UnterminatedConditional,
                                                 DiagCode::UnmatchedConditional}))
        << r->messages();
    EXPECT_EQ(r->where(r->diagnostics.diagnostics()[0].span.begin), a + ":4:1");
    EXPECT_EQ(r->where(r->diagnostics.diagnostics()[1].span.begin), a + ":5:1");
    EXPECT_EQ(r->where(r->diagnostics.diagnostics()[2].span.begin), main + ":5:1");
}

TEST(PreprocessorIncludes, InvocationDoesNotRunPastAFileEnd) {
    TempDir dir;
    std::string main = dir.write("main.slang", "#define F(x) [x]\n#include \"a.slang\"\n1) after F\n(2)\n");
    dir.write("a.slang", "F(\n");
    auto r = preprocessFile(main);
    EXPECT_EQ(r->text(), "1 ) after [ 2 ]");
    EXPECT_EQ(r->codes(), std::vector<DiagCode>{DiagCode::UnterminatedMacroCall});
    // A name at the end of a file is not invoked by a '(' in the includer.
    dir.write("b.slang", "F\n");
    std::string main2 = dir.write("main2.slang", "#define F(x) [x]\n#include \"b.slang\"\n(3)\n");
    EXPECT_EQ(preprocessFile(main2)->text(), "F ( 3 )");
}

}  // namespace
}  // namespace facet::compiler::testing
