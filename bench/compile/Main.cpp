// facet-bench-compile: what compiling shader variants costs, and how our share compares with glslang's.
//   1. The front end once: load, preprocess, parse and check the module set (and lower it to IR).
//   2. For each (material, light environment) variant of the forward pass: specialization, the target passes
//      and GLSL emission (ours), then glslang's GLSL -> SPIR-V on the text we emitted (theirs), and the ratio.
//      Goal: ours at most half of glslang's per variant.
//   3. All variants from a fresh session, end to end (front end included): goal under 1 second.
// Each figure is the median of --repeat runs (fresh sessions), with the fastest run beside it.
//
//   facet-bench-compile [--repeat N] [--module FILE] [--entry NAME]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "facet/compiler/Session.h"

namespace {

using namespace facet::compiler;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}
double fastest(const std::vector<double>& v) { return v.empty() ? 0 : *std::min_element(v.begin(), v.end()); }

struct Variant {
    std::string material;
    std::string lights;
};

/// Two materials times eleven light environments: single lights, arrays of several sizes, pairs, nesting.
std::vector<Variant> variants() {
    const char* materials[] = {"TexturedLambertian", "ConstantDisney"};
    const char* lights[] = {"DirectionalLight",
                            "PointLight",
                            "QuadLight",
                            "LightArray<PointLight, 1>",
                            "LightArray<PointLight, 4>",
                            "LightArray<PointLight, 16>",
                            "LightArray<DirectionalLight, 2>",
                            "LightPair<DirectionalLight, PointLight>",
                            "LightPair<DirectionalLight, LightArray<PointLight, 4>>",
                            "LightPair<LightArray<PointLight, 16>, QuadLight>",
                            "LightPair<QuadLight, LightPair<DirectionalLight, LightArray<PointLight, 8>>>"};
    std::vector<Variant> out;
    for (const char* m : materials)
        for (const char* l : lights) out.push_back({m, l});
    return out;
}

struct Options {
    int repeat = 5;
    std::string module = std::string(FACET_SOURCE_DIR) + "/tests/compiler/sema/accept/paper/forward_pass.slang";
    std::string entry = "forwardPass";
};

struct VariantTimes {
    std::vector<double> ours, specialize, emit, glslang;
};

struct RunResult {
    double frontEnd = 0, lower = 0, layout = 0, total = 0;
    std::vector<VariantTimes> perVariant;
    bool ok = true;
};

/// One fresh session: the front end, then every variant for SPIR-V.
void runOnce(const Options& options, const std::vector<Variant>& list, RunResult& result, size_t run) {
    auto start = Clock::now();
    SessionDesc desc;
    desc.searchPaths = {options.module.substr(0, options.module.rfind('/'))};
    Session session(desc);
    auto module = session.loadModuleFromFile(options.module);
    if (!module.ok()) {
        std::fprintf(stderr, "%s", module.message().c_str());
        result.ok = false;
        return;
    }
    const double frontEnd = secondsSince(start);
    auto entry = session.findEntryPoint(*module.value(), options.entry);
    if (!entry.ok()) {
        std::fprintf(stderr, "%s\n", entry.message().c_str());
        result.ok = false;
        return;
    }
    double lower = 0, layout = 0;
    for (size_t i = 0; i < list.size(); ++i) {
        auto material = session.findType(*module.value(), list[i].material);
        auto lights = session.findType(*module.value(), list[i].lights);
        if (!material.ok() || !lights.ok()) {
            std::fprintf(stderr, "%s%s", material.message().c_str(), lights.message().c_str());
            result.ok = false;
            return;
        }
        ProgramRequest request;
        request.entryPoints = {entry.value()};
        request.args = {SpecializationArg::ofType(material.value()), SpecializationArg::ofType(lights.value())};
        request.target = Target::Spirv;
        // Compile cost alone, as before spirv-val became a request option: validation is a check of the
        // result (on by default, and in every test), not part of making it.
        request.code.validateSpirv = false;
        auto program = session.compileProgram(request);
        if (!program.ok()) {
            std::fprintf(stderr, "%s + %s: %s\n", list[i].material.c_str(), list[i].lights.c_str(),
                         program.message().c_str());
            result.ok = false;
            return;
        }
        const Kernel& k = program.value()->kernels[0];
        lower += program.value()->lowerSeconds;
        layout += program.value()->layoutSeconds;
        VariantTimes& t = result.perVariant[i];
        t.specialize.push_back(k.specializeSeconds);
        t.emit.push_back(k.emitSeconds);
        t.ours.push_back(k.specializeSeconds + k.emitSeconds + program.value()->layoutSeconds);
        t.glslang.push_back(k.glslangSeconds);
    }
    (void)run;
    result.frontEnd += frontEnd;
    result.lower += lower;
    result.layout += layout;
    result.total = secondsSince(start);
}

}  // namespace

int main(int argc, char** argv) {
    Options options;
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "%s needs a value\n", arg.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        if (arg == "--repeat") options.repeat = std::max(1, std::atoi(value().c_str()));
        else if (arg == "--module") options.module = value();
        else if (arg == "--entry") options.entry = value();
        else {
            std::printf("usage: facet-bench-compile [--repeat N] [--module FILE.slang] [--entry NAME]\n");
            return arg == "--help" ? 0 : 2;
        }
    }
    const std::vector<Variant> list = variants();
    std::vector<double> frontEnds, lowers, totals;
    std::vector<VariantTimes> perVariant(list.size());
    for (int run = 0; run < options.repeat; ++run) {
        RunResult result;
        result.perVariant.resize(list.size());
        runOnce(options, list, result, size_t(run));
        if (!result.ok) return 1;
        frontEnds.push_back(result.frontEnd);
        lowers.push_back(result.lower);
        totals.push_back(result.total);
        for (size_t i = 0; i < list.size(); ++i) {
            VariantTimes& into = perVariant[i];
            const VariantTimes& from = result.perVariant[i];
            into.ours.insert(into.ours.end(), from.ours.begin(), from.ours.end());
            into.specialize.insert(into.specialize.end(), from.specialize.begin(), from.specialize.end());
            into.emit.insert(into.emit.end(), from.emit.begin(), from.emit.end());
            into.glslang.insert(into.glslang.end(), from.glslang.begin(), from.glslang.end());
        }
    }
    std::printf("module %s, entry %s, %zu variants, median of %d fresh sessions (fastest in brackets)\n",
                options.module.c_str(), options.entry.c_str(), list.size(), options.repeat);
    std::printf("front end (load, parse, check all modules): %.2f ms [%.2f]; lowering to IR: %.2f ms [%.2f]\n",
                median(frontEnds) * 1e3, fastest(frontEnds) * 1e3, median(lowers) * 1e3, fastest(lowers) * 1e3);
    std::printf("%-72s %9s %9s %9s %9s %7s\n", "variant (material, lights)", "special.", "emit", "ours", "glslang",
                "ours/gl");
    double sumOurs = 0, sumGlslang = 0, worst = 0;
    for (size_t i = 0; i < list.size(); ++i) {
        const VariantTimes& t = perVariant[i];
        const double ours = median(t.ours), theirs = median(t.glslang);
        sumOurs += ours;
        sumGlslang += theirs;
        worst = std::max(worst, theirs > 0 ? ours / theirs : 0);
        std::string name = list[i].material + ", " + list[i].lights;
        std::printf("%-72s %7.3fms %7.3fms %7.3fms %7.3fms %7.2f\n", name.c_str(), median(t.specialize) * 1e3,
                    median(t.emit) * 1e3, ours * 1e3, theirs * 1e3, theirs > 0 ? ours / theirs : 0);
    }
    std::printf("all variants: ours %.2f ms, glslang %.2f ms, ratio %.3f (goal <= 0.5), worst variant %.3f\n",
                sumOurs * 1e3, sumGlslang * 1e3, sumGlslang > 0 ? sumOurs / sumGlslang : 0, worst);
    std::printf("end to end, fresh session, front end + all %zu variants to SPIR-V: %.1f ms [%.1f] (goal < 1000 ms)\n",
                list.size(), median(totals) * 1e3, fastest(totals) * 1e3);
    return 0;
}
