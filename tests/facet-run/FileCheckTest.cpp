// facet-run's FileCheck (filecheck-buffer=PREFIX): the directives Slang's tests use, matched as LLVM's FileCheck
// matches them, and failures that name the directive's line.
#include <gtest/gtest.h>

#include <string>

#include "FileCheck.h"

namespace facet::run {
namespace {

std::string check(const std::string& output, const std::string& source, const std::string& prefix = "CHECK") {
    Status status = fileCheck(output, "t.slang", source, prefix);
    return status.ok() ? std::string() : status.message();
}

TEST(FileCheck, PlainAndNext) {
    EXPECT_EQ(check("type: float\n1.500000\n2.000000\n", "// CHECK: type: float\n// CHECK-NEXT: 1.5\n// CHECK-NEXT: 2.0\n"), "");
    // A plain CHECK may skip lines; NEXT may not.
    EXPECT_EQ(check("a\nb\nc\n", "//CHECK: a\n//CHECK: c\n"), "");
    std::string message = check("a\nb\nc\n", "//CHECK: a\n//CHECK-NEXT: c\n");
    EXPECT_NE(message.find("t.slang:2: error: CHECK check failed: the next line does not match 'c'"), std::string::npos)
        << message;
    EXPECT_NE(check("a\n", "// CHECK: b\n").find("no match for 'b'"), std::string::npos);
}

TEST(FileCheck, OrderMatters) {
    EXPECT_NE(check("2\n1\n", "// CHECK: 1\n// CHECK: 2\n").find("no match for '2'"), std::string::npos);
}

TEST(FileCheck, NotDagSameEmpty) {
    EXPECT_EQ(check("1\n2\n3\n", "// CHECK: 1\n// CHECK-NOT: 5\n// CHECK: 3\n"), "");
    EXPECT_NE(check("1\n5\n3\n", "// CHECK: 1\n// CHECK-NOT: 5\n// CHECK: 3\n").find("found the excluded pattern"),
              std::string::npos);
    EXPECT_EQ(check("x\nb\na\ny\n", "// CHECK: x\n// CHECK-DAG: a\n// CHECK-DAG: b\n// CHECK: y\n"), "");
    EXPECT_EQ(check("key value\n", "// CHECK: key\n// CHECK-SAME: value\n"), "");
    EXPECT_NE(check("key\nvalue\n", "// CHECK: key\n// CHECK-SAME: value\n").find("rest of the line"), std::string::npos);
    EXPECT_EQ(check("a\n\nb\n", "// CHECK: a\n// CHECK-EMPTY:\n// CHECK-NEXT: b\n"), "");
}

TEST(FileCheck, WhitespaceAndRegex) {
    EXPECT_EQ(check("value:   12\n", "// CHECK: value: 12\n"), "");
    EXPECT_EQ(check("3F800000\n", "// CHECK: {{[0-9A-F]+}}\n"), "");
    EXPECT_EQ(check("1.5 (x)\n", "// CHECK: 1.5 (x)\n"), "");  // regex characters outside {{}} are literal
    EXPECT_NE(check("a\n", "// CHECK: [[V:a]]\n").find("not supported"), std::string::npos);
}

TEST(FileCheck, PrefixIsAWordAndChosenByTheTestLine) {
    // BUF: is found only as its own word (not in XBUF:), and other prefixes are not directives.
    EXPECT_EQ(check("1\n", "//XBUF: 2\n//CHECK: 7\n//BUF: 1\n", "BUF"), "");
    EXPECT_NE(check("1\n", "// nothing here\n", "BUF").find("has no 'BUF:' lines"), std::string::npos);
    EXPECT_NE(check("1\n", "// CHECK-COUNT-2: 1\n").find("unsupported FileCheck directive 'CHECK-COUNT-2:'"),
              std::string::npos);
}

}  // namespace
}  // namespace facet::run
