// facet-bench-frontend: how fast the front end (preprocess + parse + check) is.
//   1. a generated module of at least --lines lines (default 60,000), in process, each phase timed, the median
//      of --repeat runs: MB/s, microseconds per function;
//   2. the shader library and the paper's module set, file by file, through the same path as facetc;
//   3. facetc as a process: start + check of a small file (median of 30), and the whole generated module
//      (wall time and peak resident memory of that process).
// It prints figures; it is not a test. A generated module that does not check cleanly is a bench failure.
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <spawn.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "Facetc.h"
#include "ModuleGenerator.h"
#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/Parser.h"
#include "facet/compiler/Preprocessor.h"
#include "facet/compiler/sema/SemanticChecker.h"

extern char** environ;

namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;
using namespace facet;
using namespace facet::compiler;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

/// This thread's CPU time: on a machine shared with other work, wall time includes waiting for a core.
double threadCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
}

struct PhaseTimes {
    double preprocess = 0, parse = 0, check = 0;
    double cpu = 0;  // the three phases' CPU time
    double total() const { return preprocess + parse + check; }
};

/// One in-process run of the three phases over `text`; fails loudly when the text does not check cleanly.
PhaseTimes checkInProcess(const std::string& text) {
    PhaseTimes times;
    SourceManager sources;
    DiagnosticSink diagnostics;
    FileId file = sources.addFile("generated.slang", text);
    const double cpuStart = threadCpuSeconds();
    auto start = Clock::now();
    Preprocessor preprocessor(sources, diagnostics, PreprocessorOptions{});
    std::vector<Token> tokens = preprocessor.preprocess(file);
    times.preprocess = secondsSince(start);
    start = Clock::now();
    ast::AstContext context;
    ast::ModuleDecl* module = Parser(tokens, sources, diagnostics, context).parseModule();
    times.parse = secondsSince(start);
    start = Clock::now();
    SemanticChecker checker(context, sources, diagnostics);
    checker.checkModule(*module);
    times.check = secondsSince(start);
    times.cpu = threadCpuSeconds() - cpuStart;
    if (!diagnostics.diagnostics().empty()) {
        std::fprintf(stderr, "the generated module does not check cleanly:\n%s",
                     formatDiagnostics(sources, diagnostics).c_str());
        std::exit(1);
    }
    return times;
}

struct ProcessRun {
    double seconds = 0;
    long peakKiB = 0;
    int status = -1;
};

ProcessRun runProcess(const std::vector<std::string>& argv) {
    std::vector<char*> args;
    for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    ProcessRun run;
    auto start = Clock::now();
    pid_t pid = 0;
    if (posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ) != 0) {
        std::fprintf(stderr, "cannot start %s\n", args[0]);
        std::exit(1);
    }
    struct rusage usage {};
    wait4(pid, &run.status, 0, &usage);
    run.seconds = secondsSince(start);
    run.peakKiB = usage.ru_maxrss;
    posix_spawn_file_actions_destroy(&actions);
    return run;
}

void writeFile(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

struct Options {
    size_t lines = 60000;
    int repeat = 5;
    std::string facetc = FACET_FACETC_PATH;
    std::vector<std::string> libraryDirs = {FACET_SOURCE_DIR "/shaderlib", FACET_SOURCE_DIR "/tests/compiler/sema/accept"};
};

Options parseOptions(int argc, char** argv) {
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
        if (arg == "--lines") options.lines = std::stoul(value());
        else if (arg == "--repeat") options.repeat = std::max(1, std::stoi(value()));
        else if (arg == "--facetc") options.facetc = value();
        else if (arg == "--library") options.libraryDirs = {value()};
        else {
            std::printf("usage: facet-bench-frontend [--lines N] [--repeat R] [--facetc PATH] [--library DIR]\n");
            std::exit(arg == "--help" ? 0 : 2);
        }
    }
    return options;
}

void benchGeneratedModule(const Options& options, const facet::bench::GeneratedModule& module) {
    std::vector<double> preprocess, parse, check, total, cpu;
    for (int run = 0; run < options.repeat; ++run) {
        PhaseTimes times = checkInProcess(module.text);
        preprocess.push_back(times.preprocess);
        parse.push_back(times.parse);
        check.push_back(times.check);
        total.push_back(times.total());
        cpu.push_back(times.cpu);
    }
    const double megabytes = module.text.size() / 1e6;
    const double seconds = median(total);
    std::printf("generated module: %zu lines, %.2f MB, %zu functions (median of %d runs)\n", module.lines,
                megabytes, module.functions, options.repeat);
    std::printf("  preprocess %7.1f ms  %6.1f MB/s\n", median(preprocess) * 1e3, megabytes / median(preprocess));
    std::printf("  parse      %7.1f ms  %6.1f MB/s\n", median(parse) * 1e3, megabytes / median(parse));
    std::printf("  check      %7.1f ms  %6.1f MB/s\n", median(check) * 1e3, megabytes / median(check));
    std::printf("  all three  %7.1f ms  %6.1f MB/s  %.2f us per function   (goal: >= 10 MB/s)\n", seconds * 1e3,
                megabytes / seconds, seconds * 1e6 / module.functions);
    // On a shared machine the fastest run and the CPU time show the work itself, without the waits for a core.
    const double fastest = *std::min_element(total.begin(), total.end());
    std::printf("  all three, fastest run %.1f ms (%.1f MB/s); CPU time median %.1f ms (%.1f MB/s)\n", fastest * 1e3,
                megabytes / fastest, median(cpu) * 1e3, megabytes / median(cpu));
}

/// A module part (`implementing m;` first) is checked through the module that `__include`s it, not alone.
bool isModulePart(const fs::path& path) {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line.compare(first, 2, "//") == 0) continue;
        return line.compare(first, 12, "implementing") == 0;
    }
    return false;
}

void benchLibrary(const Options& options) {
    std::vector<fs::path> files;
    for (const std::string& dir : options.libraryDirs) {
        if (!fs::is_directory(dir)) continue;
        for (const auto& entry : fs::recursive_directory_iterator(dir))
            if (entry.is_regular_file() && entry.path().extension() == ".slang" && !isModulePart(entry.path()))
                files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) {
        std::printf("shader library: no .slang files found\n");
        return;
    }
    size_t bytes = 0, failed = 0;
    std::vector<double> runs;
    for (int run = 0; run < options.repeat; ++run) {
        auto start = Clock::now();
        for (const fs::path& file : files) {
            driver::Options check;
            check.inputFiles = {file.string()};
            check.includePaths = {file.parent_path().string()};
            for (const std::string& dir : options.libraryDirs) check.includePaths.push_back(dir);
            driver::FacetcResult result = driver::runFacetc(check);
            if (run == 0) {
                bytes += fs::file_size(file);
                if (!result.succeeded()) ++failed;
            }
        }
        runs.push_back(secondsSince(start));
    }
    const double seconds = median(runs);
    std::printf("shader library: %zu files, %.1f KB, each checked with its imports: %.1f ms, %.2f ms per file, "
                "%.1f MB/s of file text%s\n",
                files.size(), bytes / 1e3, seconds * 1e3, seconds * 1e3 / files.size(), bytes / 1e6 / seconds,
                failed ? (" (" + std::to_string(failed) + " with errors)").c_str() : "");
}

void benchProcess(const Options& options, const facet::bench::GeneratedModule& module) {
    if (!fs::exists(options.facetc)) {
        std::printf("facetc: not found at %s\n", options.facetc.c_str());
        return;
    }
    const fs::path dir = fs::temp_directory_path() / ("facet-bench-frontend-" + std::to_string(getpid()));
    fs::create_directories(dir);
    const fs::path small = dir / "small.slang";
    writeFile(small, "struct Light { float3 direction; float3 color; };\n"
                     "float3 shade(Light light, float3 n) { return light.color * saturate(dot(n, -light.direction)); }\n");
    const fs::path large = dir / "generated.slang";
    writeFile(large, module.text);

    std::vector<double> starts;
    for (int run = 0; run < 30; ++run) {
        ProcessRun result = runProcess({options.facetc, small.string()});
        if (result.status != 0) {
            std::printf("facetc failed on the small file\n");
            std::exit(1);
        }
        starts.push_back(result.seconds);
    }
    std::printf("facetc process, small file: %.2f ms start + check (median of 30, min %.2f)   (goal: < 10 ms)\n",
                median(starts) * 1e3, *std::min_element(starts.begin(), starts.end()) * 1e3);
    ProcessRun whole = runProcess({options.facetc, large.string()});
    std::printf("facetc process, generated module: %.1f ms, peak resident memory %.1f MiB (%.0f bytes per source "
                "byte)%s\n",
                whole.seconds * 1e3, whole.peakKiB / 1024.0, whole.peakKiB * 1024.0 / module.text.size(),
                whole.status == 0 ? "" : " (FAILED)");
    fs::remove_all(dir);
}

}  // namespace

int main(int argc, char** argv) {
    const Options options = parseOptions(argc, argv);
    const facet::bench::GeneratedModule module = facet::bench::generateModule(options.lines);
    // The processes first: a spawned child's peak-memory figure starts from this process's size at the spawn.
    benchProcess(options, module);
    benchGeneratedModule(options, module);
    benchLibrary(options);
    return 0;
}
