// Reflection against the drivers, for every shape of the corpus (shapes/): every plain-data field layout/
// reports for a buffer (offset, array stride, matrix stride, and which vectors a matrix stores)
// must equal what the GL driver reports for our GL GLSL (gl-egl, gl-osmesa) and what the SPIR-V decorations of
// our Vulkan SPIR-V say. A failure names the shape, the buffer, the path and the numbers of every source.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <optional>

#include "GlDriver.h"
#include "ReflectedBuffers.h"
#include "ShapeCorpus.h"
#include "SpirvDecorations.h"

namespace facet::layoutdriver {
namespace {

using compiler::Target;

/// One driver's numbers per reflected buffer, in the order of CompiledShape::buffers.
using DriverView = std::vector<ResolvedBuffer>;

Result<DriverView> spirvView(const CompiledShape& compiled) {
    const auto blocks = spirvBuffers(compiled.spirv);
    DriverView view;
    for (const ReflectedBuffer& buffer : compiled.buffers) {
        auto it = blocks.find({buffer.vkSet, buffer.vkBinding});
        if (it == blocks.end())
            return makeError("spirv: no block at set " + std::to_string(buffer.vkSet) + " binding " +
                             std::to_string(buffer.vkBinding) + " for " + buffer.label);
        view.push_back(resolveMembers(buffer, it->second));
    }
    return view;
}

Result<DriverView> glView(GlDriver& driver, const CompiledShape& compiled) {
    Result<GlBuffers> blocks = driver.introspect(compiled.code);
    if (!blocks.ok()) return blocks.error();
    DriverView view;
    for (const ReflectedBuffer& buffer : compiled.buffers) {
        auto it = blocks.value().find({buffer.kind, buffer.glBinding});
        if (it == blocks.value().end())
            return makeError(std::string(driver.name()) + ": no " +
                             (buffer.kind == BufferKind::Uniform ? "uniform block" : "storage block") + " at binding " +
                             std::to_string(buffer.glBinding) + " for " + buffer.label);
        view.push_back(resolveMembers(buffer, it->second));
    }
    return view;
}

/// A shape the compiler refuses today: the refusal must still come, with its message (a silent acceptance
/// would leave the shape untested; an acceptance means the directive should go and the shape be compared).
void expectRefused(const Shape& shape, Target target, const std::string& message) {
    compiler::Session session(shapeSessionDesc());
    Result<CompiledShape> compiled = compileShape(session, shape, target);
    ASSERT_FALSE(compiled.ok()) << shape.name << " now compiles for " << compiler::targetName(target)
                                << ": remove its LAYOUT-DRIVER-UNSUPPORTED line so the drivers check it";
    EXPECT_NE(compiled.message().find(message), std::string::npos) << compiled.message();
    std::printf("[layout-driver] %s: refused for %s as expected (%s)\n", shape.name.c_str(),
                compiler::targetName(target), message.c_str());
}

/// FACET_LAYOUT_DRIVER_DUMP=1: every path with the reflected and the driver's numbers, to see what was compared.
void dumpTable(const CompiledShape& compiled, const std::string& testedName, const DriverView& tested) {
    for (size_t i = 0; i < compiled.buffers.size(); ++i) {
        std::printf("  %s (%s)\n", compiled.buffers[i].label.c_str(), testedName.c_str());
        for (const compiler::layout::UniformField& f : compiled.buffers[i].fields) {
            auto it = tested[i].byPath.find(f.path);
            const DriverValues v = it != tested[i].byPath.end() ? it->second : DriverValues{};
            std::printf(
                "    %-28s offset %4u/%-4lld arrayStride %3u/%-4lld matrixStride %2u/%-3lld vectors %lldx%lld%s\n",
                f.path.c_str(), f.offset, (long long)v.offset, f.arrayStride, (long long)v.arrayStride, f.matrixStride,
                (long long)v.matrixStride, (long long)v.storedVectors, (long long)v.vectorSize,
                v.derived ? " derived" : "");
        }
    }
}

/// Compares `tested` with the reflection of `compiled`, printing `other` beside it in messages.
void expectAgreement(const Shape& shape, const CompiledShape& compiled, const std::string& testedName,
                     const DriverView& tested, const std::string& otherName, const DriverView* other) {
    ASSERT_FALSE(compiled.buffers.empty()) << shape.name << " has no data buffer to compare:\n" << compiled.blocks;
    size_t compared = 0;
    for (size_t i = 0; i < compiled.buffers.size(); ++i) {
        std::vector<NamedSource> others;
        if (other && i < other->size()) others.push_back({otherName, &(*other)[i]});
        for (const std::string& problem :
             compareBuffer(shape.name, compiled.buffers[i], {testedName, &tested[i]}, others, compared))
            ADD_FAILURE() << problem;
    }
    if (std::getenv("FACET_LAYOUT_DRIVER_DUMP")) dumpTable(compiled, testedName, tested);
    if (::testing::Test::HasFailure()) ADD_FAILURE() << "GLSL:\n" << compiled.code << "\nblocks:\n" << compiled.blocks;
    ::testing::Test::RecordProperty("paths", int(compared));
    std::printf("[layout-driver] %s: %zu paths in %zu buffers %s %s\n", shape.name.c_str(), compared,
                compiled.buffers.size(), ::testing::Test::HasFailure() ? "DISAGREE with" : "agree with",
                testedName.c_str());
}

class LayoutDriver : public ::testing::TestWithParam<std::string> {
protected:
    const Shape& shape() const { return shapeNamed(GetParam()); }

    /// gl-egl's numbers when that backend is requested and starts, for printing beside SPIR-V's.
    static std::optional<DriverView> eglViewIfAvailable(const CompiledShape& glCompiled) {
        if (!backendRequested(rhi::Backend::GlEgl)) return std::nullopt;
        Result<GlDriver*> driver = GlDriver::forBackend(rhi::Backend::GlEgl);
        if (!driver.ok()) return std::nullopt;
        Result<DriverView> view = glView(*driver.value(), glCompiled);
        if (!view.ok()) return std::nullopt;
        return view.value();
    }

    void checkGl(rhi::Backend backend) {
        const Shape& s = shape();
        if (!backendRequested(backend)) GTEST_SKIP() << "not in FACET_BACKENDS";
        Result<GlDriver*> driver = GlDriver::forBackend(backend);
        ASSERT_TRUE(driver.ok()) << "a requested backend must start: " << driver.message();
        if (!s.unsupported.empty()) return expectRefused(s, Target::GlslOpenGL, s.unsupported);
        if (!s.unsupportedGl.empty()) return expectRefused(s, Target::GlslOpenGL, s.unsupportedGl);
        compiler::Session session(shapeSessionDesc());
        Result<CompiledShape> compiled = compileShape(session, s, Target::GlslOpenGL);
        ASSERT_TRUE(compiled.ok()) << compiled.message();
        Result<DriverView> view = glView(*driver.value(), compiled.value());
        ASSERT_TRUE(view.ok()) << view.message() << "\nGLSL:\n" << compiled.value().code;
        Result<CompiledShape> spirv = compileShape(session, s, Target::Spirv);
        std::optional<DriverView> spirvNumbers;
        if (spirv.ok())
            if (Result<DriverView> v = spirvView(spirv.value()); v.ok()) spirvNumbers = v.value();
        expectAgreement(s, compiled.value(), driver.value()->name(), view.value(), "spirv",
                        spirvNumbers ? &*spirvNumbers : nullptr);
    }
};

TEST_P(LayoutDriver, SpirvDecorations) {
    const Shape& s = shape();
    if (!s.unsupported.empty()) return expectRefused(s, Target::Spirv, s.unsupported);
    compiler::Session session(shapeSessionDesc());
    Result<CompiledShape> compiled = compileShape(session, s, Target::Spirv);
    ASSERT_TRUE(compiled.ok()) << compiled.message();
    ASSERT_FALSE(compiled.value().spirv.empty());
    Result<DriverView> view = spirvView(compiled.value());
    ASSERT_TRUE(view.ok()) << view.message() << "\nGLSL:\n" << compiled.value().code;
    std::optional<DriverView> egl;
    if (Result<CompiledShape> gl = compileShape(session, s, Target::GlslOpenGL); gl.ok())
        egl = eglViewIfAvailable(gl.value());
    expectAgreement(s, compiled.value(), "spirv", view.value(), "gl-egl", egl ? &*egl : nullptr);
}

TEST_P(LayoutDriver, GlEgl) { checkGl(rhi::Backend::GlEgl); }
TEST_P(LayoutDriver, GlOsmesa) { checkGl(rhi::Backend::GlOsmesa); }

std::vector<std::string> shapeNames() {
    std::vector<std::string> names;
    for (const Shape& s : shapeCorpus()) names.push_back(s.name);
    return names;
}

INSTANTIATE_TEST_SUITE_P(Shapes, LayoutDriver, ::testing::ValuesIn(shapeNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string name = info.param;
                             for (char& c : name)
                                 if (c == '-') c = '_';
                             return name;
                         });

TEST(LayoutDriverCorpus, HasAtLeastFortyShapes) { EXPECT_GE(shapeCorpus().size(), 40u); }

}  // namespace
}  // namespace facet::layoutdriver
