// facet-fit-ltc: fits the LTC matrices of the GGX lobe into the generated module
// shaderlib/lights/quad_light_ltc_table.slang, which quad_light.slang imports.
//   facet-fit-ltc --write FILE    fits and writes FILE, the whole module (created or replaced)
//   facet-fit-ltc --check FILE    fits and fails (exit 1) unless FILE's table is what the fit makes
//   facet-fit-ltc --print         fits and prints the module
// Options: --size N (grid points per axis, default 16), --report (per-cell fit error on stderr).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "LtcFit.h"
#include "LtcTable.h"

namespace {

using namespace facet;

Result<std::string> readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return makeError("cannot open " + path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

Status writeFile(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) return makeError("cannot write " + path);
    out << text;
    return out ? Status() : Status(makeError("writing " + path + " failed"));
}

void report(const ltc::LtcTable& table) {
    double worst = 0, sum = 0;
    for (const ltc::LtcCell& cell : table.cells) {
        std::fprintf(stderr, "roughness %.4f cos %.4f  A+B %.5f  B %.5f  L1 %.4f\n", cell.roughness, cell.cosTheta,
                     cell.magnitude, cell.fresnel, cell.l1Error);
        worst = std::max(worst, cell.l1Error);
        sum += cell.l1Error;
    }
    std::fprintf(stderr, "L1 distance of the LTC to the normalized lobe: mean %.4f, max %.4f (of 2)\n",
                 sum / table.cells.size(), worst);
}

int usage() {
    std::cerr << "usage: facet-fit-ltc (--write FILE | --check FILE | --print) [--size N] [--report]\n";
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    std::string mode, path;
    ltc::FitOptions options;
    bool wantReport = false;
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        if ((arg == "--write" || arg == "--check") && i + 1 < argc) {
            mode = arg, path = argv[++i];
        } else if (arg == "--print") {
            mode = arg;
        } else if (arg == "--size" && i + 1 < argc) {
            options.size = std::atoi(argv[++i]);
            if (options.size < 2 || options.size > 64) return usage();
        } else if (arg == "--report") {
            wantReport = true;
        } else {
            return usage();
        }
    }
    if (mode.empty()) return usage();

    auto start = std::chrono::steady_clock::now();
    ltc::LtcTable table = ltc::fitTable(options);
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (wantReport) report(table);
    std::fprintf(stderr, "fitted %dx%d cells in %.1f s\n", options.size, options.size, seconds);
    const std::string module = ltc::formatModule(table);

    if (mode == "--print") {
        std::cout << module;
        return 0;
    }
    if (mode == "--write") {
        Status written = writeFile(path, module);
        if (!written.ok()) {
            std::cerr << "facet-fit-ltc: " << written.message() << "\n";
            return 1;
        }
        std::cerr << "wrote the LTC table module " << path << "\n";
        return 0;
    }
    Result<std::string> text = readFile(path);
    if (!text.ok()) {
        std::cerr << "facet-fit-ltc: " << text.message() << "\n";
        return 1;
    }
    // --check: the file's numbers against a fresh fit, to the precision they are printed with (7 digits),
    // loosened a little so a different compiler's last-bit rounding cannot fail it.
    Result<ltc::ShaderTable> inFile = ltc::parseTable(text.value());
    if (!inFile.ok()) {
        std::cerr << "facet-fit-ltc: " << path << ": " << inFile.message() << "\n";
        return 1;
    }
    std::string difference = ltc::compareTables(ltc::shaderTableOf(table), inFile.value(), 1e-5);
    if (!difference.empty()) {
        std::cerr << "facet-fit-ltc: " << path << ": the LTC table is stale: " << difference
                  << "\n  (run facet-fit-ltc --write " << path << ")\n";
        return 1;
    }
    std::cerr << path << ": the LTC table matches the fit\n";
    return 0;
}
