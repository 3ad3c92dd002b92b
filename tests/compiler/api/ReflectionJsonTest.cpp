// Reflection JSON goldens: each golden/NAME.slang is compiled through the API as its header says and its
// reflection compared with golden/NAME.json (FACET_UPDATE_GOLDEN=1 rewrites them). Header lines:
//   //REFLECT-FILE: PATH          the module to load instead of this file (relative to it)
//   //REFLECT-ENTRY: NAME STAGE   an entry point of the program (several allowed)
//   //REFLECT-SPECIALIZE: A,B<C>  the generic arguments, split at top-level commas
//   //REFLECT-NO-CODEGEN: yes     lay the program out only (an unspecialized program's reflection)
// The bindings must not depend on the target: the JSON for GLSL (Vulkan and GL) equals the SPIR-V one but
// for the "target" line.
#include <gtest/gtest.h>

#include "Golden.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "facet/compiler/ReflectionJson.h"
#include "facet/compiler/Session.h"

namespace facet::compiler::testing {
namespace {

namespace fs = std::filesystem;
const fs::path kGolden = fs::path(FACET_SOURCE_DIR) / "tests/compiler/api/golden";


std::vector<std::string> splitTopLevelCommas(const std::string& text) {
    std::vector<std::string> parts(1);
    int depth = 0;
    for (char c : text) {
        if (c == '<' || c == '(') ++depth;
        if (c == '>' || c == ')') --depth;
        if (c == ',' && depth == 0) parts.emplace_back();
        else parts.back() += c;
    }
    return parts;
}

struct Header {
    fs::path file;
    std::vector<std::pair<std::string, Stage>> entries;
    std::vector<std::string> args;
    bool noCodegen = false;
};

Header readHeader(const fs::path& golden) {
    Header header;
    header.file = golden;
    std::istringstream in(facet::test::readText(golden));
    std::string line;
    while (std::getline(in, line) && line.rfind("//REFLECT-", 0) == 0) {
        std::string key = line.substr(10, line.find(':') - 10);
        std::string value = line.substr(line.find(':') + 2);
        if (key == "FILE") header.file = golden.parent_path() / value;
        if (key == "SPECIALIZE") header.args = splitTopLevelCommas(value);
        if (key == "NO-CODEGEN") header.noCodegen = true;
        if (key == "ENTRY") {
            std::string name = value.substr(0, value.find(' '));
            std::string stage = value.substr(value.find(' ') + 1);
            header.entries.emplace_back(name, stage == "vertex"     ? Stage::Vertex
                                              : stage == "fragment" ? Stage::Fragment
                                                                    : Stage::Compute);
        }
    }
    return header;
}

Result<std::string> reflect(const Header& header, Target target) {
    SessionDesc desc;
    desc.searchPaths = {header.file.parent_path().string()};
    Session session(desc);
    auto module = session.loadModuleFromFile(header.file.string());
    if (!module.ok()) return module.error();
    ProgramRequest request;
    request.target = target;
    request.code.generateCode = !header.noCodegen;
    for (const auto& [name, stage] : header.entries) {
        auto entry = session.findEntryPoint(*module.value(), name, stage);
        if (!entry.ok()) return entry.error();
        request.entryPoints.push_back(entry.value());
    }
    for (const std::string& arg : header.args) {
        auto type = session.findType(*module.value(), arg);
        if (!type.ok()) return type.error();
        request.args.push_back(SpecializationArg::ofType(type.value()));
    }
    auto program = session.compileProgram(request);
    if (!program.ok()) return program.error();
    return reflectionJson(*program.value(), header.file.filename().string());
}

class ReflectionGolden : public ::testing::TestWithParam<std::string> {};

TEST_P(ReflectionGolden, MatchesTheExpectedJson) {
    const fs::path source = kGolden / GetParam();
    Header header = readHeader(source);
    ASSERT_FALSE(header.entries.empty()) << source << " has no //REFLECT-ENTRY line";
    auto json = reflect(header, Target::Spirv);
    ASSERT_TRUE(json.ok()) << json.message();
    const fs::path golden = fs::path(source).replace_extension(".json");
    facet::test::expectGolden(golden, json.value());
    for (Target other : {Target::GlslVulkan, Target::GlslOpenGL}) {
        auto otherJson = reflect(header, other);
        ASSERT_TRUE(otherJson.ok()) << otherJson.message();
        std::string expected = json.value();
        const std::string from = "\"target\": \"spirv\"";
        expected.replace(expected.find(from), from.size(), std::string("\"target\": \"") + targetName(other) + "\"");
        EXPECT_EQ(otherJson.value(), expected) << targetName(other) << " bindings differ from spirv's";
    }
}

std::vector<std::string> goldenFiles() {
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(kGolden))
        if (entry.path().extension() == ".slang") files.push_back(entry.path().filename().string());
    std::sort(files.begin(), files.end());
    return files;
}

INSTANTIATE_TEST_SUITE_P(Files, ReflectionGolden, ::testing::ValuesIn(goldenFiles()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string name = fs::path(info.param).stem().string();
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

}  // namespace
}  // namespace facet::compiler::testing
