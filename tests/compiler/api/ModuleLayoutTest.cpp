// Modules laid out on disk as Slang projects lay them out (the user guide's "Modules and Access Control"):
// each test writes a folder of files and loads its main file through a Session, as facetc and facet-run do.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <unistd.h>

#include "facet/compiler/Session.h"

namespace facet::compiler::testing {
namespace {

namespace fs = std::filesystem;

/// A fresh temporary folder holding `files` (relative path -> text); removed at the end of the test.
class Tree {
public:
    explicit Tree(const std::map<std::string, std::string>& files) {
        static std::atomic<int> counter{0};
        m_root = fs::temp_directory_path() /
                 ("facet-modules-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        fs::remove_all(m_root);
        for (const auto& [path, text] : files) {
            fs::path file = m_root / path;
            fs::create_directories(file.parent_path());
            std::ofstream(file) << text;
        }
    }
    ~Tree() { fs::remove_all(m_root); }
    std::string path(const std::string& relative) const { return (m_root / relative).string(); }

private:
    fs::path m_root;
};

/// Loads `main` from the tree with `searchPaths` (relative to the tree): "" when it checks, else the errors.
std::string load(const Tree& tree, const std::string& main, const std::vector<std::string>& searchPaths = {}) {
    SessionDesc desc;
    for (const std::string& dir : searchPaths) desc.searchPaths.push_back(tree.path(dir));
    Session session(desc);
    auto module = session.loadModuleFromFile(tree.path(main));
    return module.ok() ? "" : module.message();
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(ModuleLayout, UnderscoresInAnImportedNameAreHyphensInItsFileName) {
    Tree tree({{"main.slang", "import shader_toy;\nimport plain_name;\nfloat f() { return toy() + plain(); }\n"},
               {"shader-toy.slang", "float toy() { return 1; }\n"},
               {"plain_name.slang", "float plain() { return 2; }\n"}});
    EXPECT_EQ(load(tree, "main.slang"), "");
}

TEST(ModuleLayout, DottedAndStringImportsNameFilesInFolders) {
    Tree tree({{"main.slang", "import lib.vec_ops;\nimport \"lib/more.slang\";\nimport \"lib/more\";\nimport lib.more;\n"
                              "float f() { return twice(1) + more(); }\nfloat g(lib_more_S s) { return s.x; }\n"},
               {"lib/vec-ops.slang", "float twice(float x) { return 2 * x; }\n"},
               // Three spellings of one file: one module, so its struct is one type.
               {"lib/more.slang", "struct lib_more_S { float x; };\nfloat more() { return 3; }\n"}});
    EXPECT_EQ(load(tree, "main.slang"), "");
}

TEST(ModuleLayout, TheImportingFilesFolderIsSearchedFirstThenTheSearchPath) {
    Tree tree({{"app/main.slang", "import sub.user;\nimport shared_lib;\nfloat f() { return user() + lib(); }\n"},
               // sub/user.slang's `import helper;` finds sub/helper.slang (its own folder), not inc/helper.slang.
               {"app/sub/user.slang", "import helper;\nfloat user() { return onlyInSub(); }\n"},
               {"app/sub/helper.slang", "float onlyInSub() { return 1; }\n"},
               {"inc/helper.slang", "float notThisOne() { return 1; }\n"},
               {"inc/shared-lib.slang", "float lib() { return 4; }\n"}});
    EXPECT_EQ(load(tree, "app/main.slang", {"inc"}), "");
    EXPECT_TRUE(has(load(tree, "app/main.slang"), "E0501")) << "shared_lib is only on the search path";
}

TEST(ModuleLayout, AMissingModuleNamesTheSpellingsAndFoldersSearched) {
    Tree tree({{"app/main.slang", "import no_such.thing;\n"}, {"inc/x.slang", ""}});  // inc exists
    std::string errors = load(tree, "app/main.slang", {"inc"});
    EXPECT_TRUE(has(errors, "main.slang:1:1: error E0501: cannot find module 'no_such.thing'")) << errors;
    EXPECT_TRUE(has(errors, "'no-such/thing.slang', 'no_such/thing.slang'")) << errors;
    EXPECT_TRUE(has(errors, tree.path("app")) && has(errors, tree.path("inc"))) << errors;
}

TEST(ModuleLayout, AModuleOfSeveralFilesSharesOneScope) {
    // The user guide's example: every spelling of `__include` and `implementing`, a file including itself,
    // parts that use each other's declarations whatever the order.
    Tree tree({{"m.slang", "module m;\n__include m;\n__include \"b\";\n__include \"c.slang\";\n"
                           "void test() { f_a(); f_b(); f_c(); }\n"},
               {"a.slang", "implementing m;\nvoid f_a() {}\n"},
               {"b.slang", "implementing \"m\";\n__include a;\nvoid f_b() { f_a(); f_c(); }\n"},
               {"c.slang", "implementing \"m.slang\";\nvoid f_c() { f_a(); f_b(); }\n"},
               {"main.slang", "import m;\nvoid g() { test(); f_a(); }\n"}});
    EXPECT_EQ(load(tree, "m.slang"), "");
    EXPECT_EQ(load(tree, "main.slang"), "");
}

TEST(ModuleLayout, IncludeNamesFollowTheFileNameRuleAndSubfolders) {
    Tree tree({{"utils.slang", "module utils;\n__include utils.tone_map;\n__include \"utils/fill\";\n"},
               {"utils/tone-map.slang", "implementing utils;\nfloat tone(float x) { return fill(x) / 2; }\n"},
               {"utils/fill.slang", "implementing utils;\nfloat fill(float x) { return x; }\n"},
               {"main.slang", "import utils;\nfloat f() { return tone(2); }\n"}});
    EXPECT_EQ(load(tree, "main.slang"), "");
}

TEST(ModuleLayout, ExportedImportReexports) {
    Tree tree({{"main.slang", "import all;\nfloat f() { return base() + top(); }\n"},
               {"all.slang", "__exported import base_lib;\nfloat top() { return 1; }\n"},
               {"base-lib.slang", "float base() { return 2; }\n"},
               {"plain.slang", "import base_lib;\n"},
               {"main2.slang", "import plain;\nfloat f() { return base(); }\n"}});
    EXPECT_EQ(load(tree, "main.slang"), "");
    EXPECT_TRUE(has(load(tree, "main2.slang"), "E0301")) << "a plain import does not re-export";
}

TEST(ModuleLayout, ErrorsAreLocated) {
    Tree tree({{"cycle.slang", "import cycle_two;\n"},
               {"cycle-two.slang", "import \"cycle.slang\";\n"},
               {"m.slang", "module m;\n__include wrong;\n__include twice;\nstruct Dup { float x; };\n"},
               {"wrong.slang", "implementing other;\n"},
               {"twice.slang", "implementing m;\nstruct Dup { float y; };\n"},
               {"helper_user.slang", "import m_part;\n"},
               {"m2.slang", "module m2;\n__include m_part;\n"},
               {"m-part.slang", "implementing m2;\n"}});
    std::string cycle = load(tree, "cycle.slang");
    EXPECT_TRUE(has(cycle, "cycle-two.slang:1:1: error E0502")) << cycle;
    std::string m = load(tree, "m.slang");
    EXPECT_TRUE(has(m, "wrong.slang:1:1: error E0504: this file implements module 'other', but module 'm' includes it")) << m;
    EXPECT_TRUE(has(m, "twice.slang:2:8: error E0303: redefinition of 'Dup'")) << m;
    std::string part = load(tree, "helper_user.slang");
    EXPECT_TRUE(has(part, "helper_user.slang:1:1: error E0505")) << part;
}

TEST(ModuleLayout, AccessControlAcrossModules) {
    Tree tree({{"a.slang", "module a;\n__include b;\n"
                           "public struct PS { internal int internalMember; public int publicMember; int plain;\n"
                           "    private int secret; public int reveal() { return secret; } };\n"
                           "internal void f() { f_b(); }\n"
                           "public interface IShape { float area(); };\n"
                           "public enum Mode { One, Two };\n"},
               {"b.slang", "implementing a;\ninternal void f_b() {}\npublic void publicFunc() {}\n"
                           "void usesInternals(PS p) { p.internalMember = 1; f(); }\n"},
               {"ok.slang", "import a;\nstruct Sq : IShape { float area() { return 1; } };\n"
                            "int g() { publicFunc(); PS p; p.publicMember = 1; Mode m = Mode.Two; return p.reveal(); }\n"},
               {"bad.slang", "import a;\nint g() {\n    f();\n    PS p;\n    p.internalMember = 1;\n    p.plain = 2;\n"
                             "    return p.secret;\n}\n"},
               {"legacy.slang", "module legacy;\nstruct L { int x; };\nint helper() { return 1; }\n"},
               {"uses-legacy.slang", "import legacy;\nint h() { L l; l.x = helper(); return l.x; }\n"}});
    EXPECT_EQ(load(tree, "ok.slang"), "");
    std::string bad = load(tree, "bad.slang");
    EXPECT_TRUE(has(bad, "bad.slang:3:5: error E0506: 'f' is internal to module 'a'")) << bad;
    EXPECT_TRUE(has(bad, "bad.slang:5:5: error E0506: 'internalMember' is internal")) << bad;
    EXPECT_TRUE(has(bad, "bad.slang:6:5: error E0506: 'plain' is internal")) << bad;
    EXPECT_TRUE(has(bad, "bad.slang:7:12: error E0506: 'secret' is private to 'PS'")) << bad;
    // A module without access modifiers keeps everything public (Facet's shader library relies on it).
    EXPECT_EQ(load(tree, "uses-legacy.slang"), "");
}

TEST(ModuleLayout, PrivateIsVisibleInTheTypeItsNestedTypesAndExtensions) {
    Tree tree({{"main.slang", "struct MyType { private int member; int f() { member = 5; return member; }\n"
                              "    struct ChildType { int g(MyType t) { return t.member; } }; };\n"
                              "extension MyType { int h() { return member; } };\n"
                              "int outer(MyType t) { return t.member; }\n"
                              "private struct NotAllowed {};\n"
                              "interface IReq { private int r(); };\n"},
               {"unused.slang", ""}});
    std::string errors = load(tree, "main.slang");
    EXPECT_TRUE(has(errors, "main.slang:4:30: error E0506: 'member' is private to 'MyType'")) << errors;
    EXPECT_TRUE(has(errors, "main.slang:5:16: error E0507")) << errors;
    EXPECT_TRUE(has(errors, "main.slang:6:30: error E0507")) << errors;
    // The uses inside the type, its nested type and its extension (lines 1 to 3) are allowed: one E0506.
    EXPECT_EQ(errors.find("E0506"), errors.rfind("E0506")) << errors;
}

TEST(ModuleLayout, TypeQueriesSeeTheModulesInternalTypes) {
    // Session::findType resolves a type as inside the module: its internal types are found.
    Tree tree({{"lib.slang", "module lib;\npublic struct Shown { public float x; };\nstruct Inner { float y; };\n"},
               {"unused.slang", ""}});
    Session session;
    auto module = session.loadModuleFromFile(tree.path("lib.slang"));
    ASSERT_TRUE(module.ok()) << module.message();
    EXPECT_TRUE(session.findType(*module.value(), "Inner").ok());
    EXPECT_TRUE(session.findType(*module.value(), "Shown").ok());
}

TEST(ModuleLayout, SessionLoadModuleTakesAModuleName) {
    Tree tree({{"lib/shader-toy.slang", "float toy() { return 1; }\n"}, {"lib/sub/deep_one.slang", ""}});
    SessionDesc desc;
    desc.searchPaths = {tree.path("lib")};
    Session session(desc);
    auto toy = session.loadModule("shader_toy");
    ASSERT_TRUE(toy.ok()) << toy.message();
    EXPECT_TRUE(session.loadModule("sub.deep_one").ok());
    EXPECT_EQ(session.loadModule("shader-toy.slang").value(), toy.value());  // one file, one module
    auto missing = session.loadModule("no_such");
    ASSERT_FALSE(missing.ok());
    EXPECT_TRUE(has(missing.message(), "E0501") && has(missing.message(), "'no-such.slang', 'no_such.slang'"))
        << missing.message();
}

}  // namespace
}  // namespace facet::compiler::testing
