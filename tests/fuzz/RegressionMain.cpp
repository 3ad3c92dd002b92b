// The ctest facet_fuzz_regressions: runs the fuzz target's LLVMFuzzerTestOneInput (FrontEndFuzzer.cpp, built
// without libFuzzer) over every file of the folders or files named on the command line, in name order.
//
// It fails when the front end crashes on one (the process dies, with the file's name printed just before) or
// when one file takes longer than the hang guard (FACET_FUZZ_HANG_SECONDS, default 120 s). The guard is a
// watchdog for hangs, not a speed test: each of these inputs takes milliseconds, the bound is for inputs that
// would never finish, and stays far away under sanitizers or on a loaded machine.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

namespace fs = std::filesystem;

std::atomic<uint64_t> g_started{0};   // inputs begun
std::atomic<uint64_t> g_finished{0};  // inputs done

}  // namespace

int main(int argc, char** argv) {
    std::vector<fs::path> files;
    for (int i = 1; i < argc; ++i) {
        fs::path arg(argv[i]);
        if (fs::is_directory(arg)) {
            for (const auto& entry : fs::directory_iterator(arg))
                if (entry.is_regular_file()) files.push_back(entry.path());
        } else if (fs::is_regular_file(arg)) {
            files.push_back(arg);
        } else {
            std::fprintf(stderr, "no such file or folder: %s\n", argv[i]);
            return 2;
        }
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) {
        std::fprintf(stderr, "no inputs (usage: %s FOLDER-OR-FILE...)\n", argv[0]);
        return 2;
    }

    int hangSeconds = 120;
    if (const char* env = std::getenv("FACET_FUZZ_HANG_SECONDS")) hangSeconds = std::max(1, std::atoi(env));
    std::thread watchdog([hangSeconds, &files, total = files.size()] {
        uint64_t seen = ~uint64_t(0);
        auto since = std::chrono::steady_clock::now();
        while (g_finished.load() < total) {
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            uint64_t started = g_started.load();
            if (started != seen) {
                seen = started;
                since = std::chrono::steady_clock::now();
            } else if (g_finished.load() < started &&
                       std::chrono::steady_clock::now() - since > std::chrono::seconds(hangSeconds)) {
                std::fprintf(stderr, "HANG: %s did not finish within %d s\n", files[started - 1].c_str(), hangSeconds);
                std::fflush(stderr);
                std::_Exit(3);
            }
        }
    });

    for (const fs::path& path : files) {
        std::ifstream in(path, std::ios::binary);
        std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::fprintf(stderr, "running %s (%zu bytes)\n", path.c_str(), bytes.size());
        std::fflush(stderr);
        auto start = std::chrono::steady_clock::now();
        g_started.fetch_add(1);
        LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
        g_finished.fetch_add(1);
        double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        std::fprintf(stderr, "  ok in %.1f ms\n", ms);
    }
    watchdog.join();
    std::printf("%zu inputs ran through the front end without a crash or a hang\n", files.size());
    return 0;
}
