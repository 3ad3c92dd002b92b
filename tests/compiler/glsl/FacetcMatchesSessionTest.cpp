// facetc and the Session are one pipeline: for every golden program (GLSL and IR goldens) and every target, what
// facetc writes equals, byte for byte, what Session::compileProgram gives for the same request built through the
// API alone. SPIR-V goes through files, as facetc writes it.
#include <gtest/gtest.h>

#include <filesystem>
#include <algorithm>
#include <cstring>
#include <sstream>

#include "Facetc.h"
#include "Golden.h"
#include "facet/compiler/Session.h"

namespace facet::compiler::driver {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> goldenPrograms() {
    std::vector<fs::path> files;
    for (const char* dir : {"tests/compiler/glsl/golden", "tests/compiler/ir/golden"})
        for (const auto& entry : fs::directory_iterator(fs::path(FACET_SOURCE_DIR) / dir))
            if (entry.path().extension() == ".slang" && !facet::test::facetcArgumentsOf(facet::test::readText(entry.path())).empty())
                files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

/// The program facetc's options name, compiled through the API without the driver.
Result<const CompiledProgram*> compileThroughApi(Session& session, const Options& options,
                                                compiler::Target target) {
    auto module = session.loadModuleFromFile(options.inputFiles[0]);
    if (!module.ok()) return module.error();
    ProgramRequest request;
    request.target = target;
    for (const EntryPointRequest& e : options.entryPoints) {
        Stage stage = e.stage == "vertex" ? Stage::Vertex : e.stage == "fragment" ? Stage::Fragment : Stage::Compute;
        auto entry = e.stage.empty() ? session.findEntryPoint(*module.value(), e.name)
                                     : session.findEntryPoint(*module.value(), e.name, stage);
        if (!entry.ok()) return entry.error();
        request.entryPoints.push_back(entry.value());
    }
    for (const std::string& arg : options.specializationArguments) {
        if (arg.find_first_not_of("-0123456789") == std::string::npos) {
            request.args.push_back(SpecializationArg::ofValue(std::stoll(arg)));
            continue;
        }
        auto type = session.findType(*module.value(), arg);
        if (!type.ok()) return type.error();
        request.args.push_back(SpecializationArg::ofType(type.value()));
    }
    return session.compileProgram(request);
}

TEST(FacetcMatchesSession, EveryGoldenProgramAndTarget) {
    fs::current_path(FACET_SOURCE_DIR);
    const fs::path out = fs::path(FACET_TEST_OUTPUT_DIR) / "facetc-matches-session";
    fs::create_directories(out);
    size_t compared = 0;
    for (const fs::path& file : goldenPrograms()) {
        const std::vector<std::string> extra = facet::test::facetcArgumentsOf(facet::test::readText(file));
        for (const char* target : {"glsl-vk", "glsl-gl", "spirv"}) {
            SCOPED_TRACE(file.filename().string() + " " + target);
            std::vector<std::string> args = extra;
            args.insert(args.begin(), {fs::relative(file).generic_string(), "-target", target});
            const bool spirv = std::string(target) == "spirv";
            auto options = parseOptions(args);
            ASSERT_TRUE(options.ok()) << options.message();
            // SPIR-V is binary: each entry's -o, as `-entry E -stage S -o F` pairs them.
            auto spirvPath = [&](const std::string& entry) { return out / (file.stem().string() + "." + entry + ".spv"); };
            if (spirv)
                for (EntryPointRequest& e : options.value().entryPoints) e.outputFile = spirvPath(e.name).string();
            FacetcResult facetc = runFacetc(options.value());
            ASSERT_TRUE(facetc.succeeded()) << facetc.diagnostics;

            SessionDesc desc;
            desc.searchPaths = options.value().includePaths;
            desc.defines = options.value().defines;
            Session session(desc);
            const compiler::Target apiTarget = spirv ? compiler::Target::Spirv
                                               : std::string(target) == "glsl-gl" ? compiler::Target::GlslOpenGL
                                                                                  : compiler::Target::GlslVulkan;
            auto program = compileThroughApi(session, options.value(), apiTarget);
            ASSERT_TRUE(program.ok()) << program.message();
            const std::vector<Kernel>& kernels = program.value()->kernels;
            if (!spirv) {
                std::string text;
                for (const Kernel& k : kernels)
                    text += (kernels.size() > 1 ? "// entry " + k.entryName + "\n" : std::string()) + k.code;
                EXPECT_EQ(facetc.output, text);
            } else {
                for (const Kernel& k : kernels) {
                    const fs::path spv = spirvPath(k.entryName);
                    const std::string bytes = facet::test::readText(spv);
                    ASSERT_EQ(bytes.size(), k.spirv.size() * 4) << spv;
                    EXPECT_EQ(0, std::memcmp(bytes.data(), k.spirv.data(), bytes.size())) << spv;
                }
            }
            ++compared;
        }
    }
    EXPECT_GE(compared, 3u * 12);
}

}  // namespace
}  // namespace facet::compiler::driver
