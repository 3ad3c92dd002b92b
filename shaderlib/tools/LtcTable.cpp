#include "LtcTable.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace facet::ltc {

namespace {

std::string number(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.7g", v);
    std::string text = buffer;
    // Always a float literal: "1" would read as an int, harmless in float4(...) but not in the scalars.
    if (text.find_first_of(".e") == std::string::npos) text += ".0";
    return text;
}

std::string float4Text(const std::array<double, 4>& v) {
    return "float4(" + number(v[0]) + ", " + number(v[1]) + ", " + number(v[2]) + ", " + number(v[3]) + ")";
}

void appendArray(std::string& out, const char* name, const std::vector<std::array<double, 4>>& values, int size,
                 const ShaderTable& table) {
    out += "static const float4 " + std::string(name) + "[" + std::to_string(values.size()) + "] = {\n";
    for (int r = 0; r < size; ++r) {
        out += "    // roughness " + number(table.minRoughness + (1.0 - table.minRoughness) * r / (size - 1)) + "\n";
        for (int c = 0; c < size; ++c) {
            out += (c % 2 == 0) ? "    " : " ";
            out += float4Text(values[size_t(r) * size + c]) + ",";
            if (c % 2 == 1 || c == size - 1) out += "\n";
        }
    }
    out += "};\n";
}

/// The bilinear lookup, written out with constant indices only: a dynamic index into a constant array
/// makes glslang copy the whole array into a local variable per access, which lavapipe compiles for
/// minutes. The sum of tent weights max(1 - |t - k|, 0) over the grid lines is bilinear interpolation.
/// Columns (view cosine) whose weight is zero are skipped; rows (roughness) are always summed. The branch
/// must be on the view cosine, which varies per pixel: roughness is often a material block's constant, and
/// lavapipe (Mesa 22.3) recompiles a shader at every descriptor bind when a branch on block values alone
/// would remove most of its code (its "inlinable uniforms"), which cost 10 ms per draw in facet-render.
void appendBilinear(std::string& out, int size) {
    out += "// Tent weight of grid line k at grid coordinate t (bilinear interpolation as a weighted sum).\n";
    out += "float ltcTent(float t, float k) { return max(1.0 - abs(t - k), 0.0); }\n";
    out += "// The tables at grid coordinates (x along roughness, y along the view cosine), both in [0, kLtcSize - 1].\n";
    out += "// Only columns (y) of non-zero weight are read, and the branch is on y alone: x is often a block constant,\n";
    out += "// and a branch on block values alone makes lavapipe recompile the shader per draw (docs/quad-light.md).\n";
    out += "void ltcBilinear(float x, float y, out float4 inverse, out float4 magnitude) {\n";
    for (int r = 0; r < size; ++r)
        out += "    float x" + std::to_string(r) + " = ltcTent(x, " + std::to_string(r) + ".0);\n";
    out += "    inverse = float4(0, 0, 0, 0);\n    magnitude = float4(0, 0, 0, 0);\n    float w;\n";
    for (int c = 0; c < size; ++c) {
        out += "    w = ltcTent(y, " + std::to_string(c) + ".0);\n    if (w > 0.0) {\n";
        for (const char* name : {"inverse", "magnitude"}) {
            std::string table = std::string(name) == "inverse" ? "kLtcInverse" : "kLtcMagnitude";
            out += "        " + std::string(name) + " += w * (";
            for (int r = 0; r < size; ++r) {
                if (r > 0) out += (r % 4 == 0) ? " +\n            " : " + ";
                out += "x" + std::to_string(r) + " * " + table + "[" + std::to_string(r * size + c) + "]";
            }
            out += ");\n";
        }
        out += "    }\n";
    }
    out += "}\n";
}

/// Reads the number after `key` ("kLtcSize = 16;"); false when the key is missing.
bool scalarAfter(const std::string& text, const std::string& key, double& value) {
    size_t at = text.find(key);
    if (at == std::string::npos) return false;
    at = text.find('=', at);
    if (at == std::string::npos) return false;
    value = std::strtod(text.c_str() + at + 1, nullptr);
    return true;
}

/// Reads every float4(...) of the array `name` in order.
Result<std::vector<std::array<double, 4>>> arrayNamed(const std::string& text, const std::string& name) {
    size_t at = text.find(name + "[");
    if (at == std::string::npos) return makeError("the LTC table has no array " + name);
    size_t end = text.find("};", at);
    if (end == std::string::npos) return makeError("the LTC array " + name + " is not closed with '};'");
    std::vector<std::array<double, 4>> values;
    for (size_t p = text.find("float4(", at); p != std::string::npos && p < end; p = text.find("float4(", p)) {
        const char* cursor = text.c_str() + p + 7;
        std::array<double, 4> v;
        for (int k = 0; k < 4; ++k) {
            char* next = nullptr;
            v[k] = std::strtod(cursor, &next);
            if (next == cursor) return makeError("unreadable number in " + name + " near offset " + std::to_string(p));
            cursor = next;
            while (*cursor == ',' || *cursor == ' ') ++cursor;
        }
        values.push_back(v);
        p = size_t(cursor - text.c_str());
    }
    return values;
}

}  // namespace

ShaderTable shaderTableOf(const LtcTable& table) {
    ShaderTable out;
    out.size = table.options.size;
    out.minRoughness = table.options.minRoughness;
    out.minCosine = table.options.minCosine;
    for (const LtcCell& cell : table.cells) {
        out.inverse.push_back({cell.inv[0], cell.inv[1], cell.inv[2], cell.inv[3]});
        out.magnitude.push_back({cell.magnitude - cell.fresnel, cell.fresnel, 0, 0});
    }
    return out;
}

std::string formatTable(const LtcTable& table) {
    ShaderTable shader = shaderTableOf(table);
    std::string out = std::string(kBeginMarker) + " (shaderlib/tools/fit_ltc.cpp; regenerate with facet-fit-ltc --write)\n";
    out += "static const int kLtcSize = " + std::to_string(shader.size) + ";\n";
    out += "static const float kLtcMinRoughness = " + number(shader.minRoughness) + ";\n";
    out += "static const float kLtcMinCosine = " + number(shader.minCosine) + ";\n";
    appendArray(out, "kLtcInverse", shader.inverse, shader.size, shader);
    appendArray(out, "kLtcMagnitude", shader.magnitude, shader.size, shader);
    appendBilinear(out, shader.size);
    out += std::string(kEndMarker) + "\n";
    return out;
}

std::string formatModule(const LtcTable& table) {
    std::string out =
        "// Generated by facet-fit-ltc --write (shaderlib/tools/fit_ltc.cpp): do not edit; docs/quad-light.md gives\n"
        "// the fitting method and its error. The LTC tables of quad_light.slang, a module of their own so the\n"
        "// light's code and the generated numbers live apart.\n"
        "// kLtcInverse[r * kLtcSize + c] holds M^-1 of the GGX lobe (with Smith height-correlated masking, f0 = 1)\n"
        "// at perceptual roughness kLtcMinRoughness + (1 - kLtcMinRoughness) * r / (kLtcSize - 1) and view cosine\n"
        "// max(1 - (c / (kLtcSize - 1))^2, kLtcMinCosine), in the frame (t1, t2, n) with the view in the x-z plane,\n"
        "// as (m00, m02, m20, m22) normalized by m11 (the edge formula is scale invariant):\n"
        "// M^-1 = [[m00, 0, m02], [0, 1, 0], [m20, 0, m22]]. kLtcMagnitude holds (A, B, 0, 0): the lobe's\n"
        "// directional albedo with Schlick's Fresnel is f0 * A + B. ltcBilinear interpolates both at grid\n"
        "// coordinates with constant indices only (docs/quad-light.md, \"Interpolation\").\n";
    out += std::string("module ") + kModuleName + ";\n\n";
    return out + formatTable(table);
}

Result<std::string> spliceTable(const std::string& text, const std::string& section) {
    size_t begin = text.find(kBeginMarker);
    size_t end = text.find(kEndMarker);
    if (begin == std::string::npos || end == std::string::npos || end < begin)
        return makeError(std::string("the file has no '") + kBeginMarker + "' ... '" + kEndMarker + "' section");
    if (text.find(kBeginMarker, begin + 1) != std::string::npos || text.find(kEndMarker, end + 1) != std::string::npos)
        return makeError("the file has more than one generated LTC section");
    size_t endOfLine = text.find('\n', end);
    endOfLine = endOfLine == std::string::npos ? text.size() : endOfLine + 1;
    return text.substr(0, begin) + section + text.substr(endOfLine);
}

Result<ShaderTable> parseTable(const std::string& text) {
    size_t begin = text.find(kBeginMarker);
    size_t end = text.find(kEndMarker);
    if (begin == std::string::npos || end == std::string::npos || end < begin)
        return makeError(std::string("the file has no '") + kBeginMarker + "' ... '" + kEndMarker + "' section");
    std::string section = text.substr(begin, end - begin);
    ShaderTable table;
    double size = 0;
    if (!scalarAfter(section, "kLtcSize", size) || !scalarAfter(section, "kLtcMinRoughness", table.minRoughness) ||
        !scalarAfter(section, "kLtcMinCosine", table.minCosine))
        return makeError("the LTC table lacks kLtcSize, kLtcMinRoughness or kLtcMinCosine");
    table.size = int(size);
    if (table.size < 2) return makeError("kLtcSize must be at least 2");
    auto inverse = arrayNamed(section, "kLtcInverse");
    if (!inverse.ok()) return inverse.error();
    auto magnitude = arrayNamed(section, "kLtcMagnitude");
    if (!magnitude.ok()) return magnitude.error();
    size_t cells = size_t(table.size) * table.size;
    if (inverse.value().size() != cells || magnitude.value().size() != cells)
        return makeError("the LTC arrays hold " + std::to_string(inverse.value().size()) + " and " +
                         std::to_string(magnitude.value().size()) + " entries, kLtcSize^2 is " + std::to_string(cells));
    table.inverse = std::move(inverse.value());
    table.magnitude = std::move(magnitude.value());
    return table;
}

std::string compareTables(const ShaderTable& expected, const ShaderTable& actual, double tolerance) {
    if (expected.size != actual.size)
        return "kLtcSize is " + std::to_string(actual.size) + ", the fit makes " + std::to_string(expected.size);
    auto close = [&](double a, double b) { return std::abs(a - b) <= tolerance * (1.0 + std::abs(a)); };
    if (!close(expected.minRoughness, actual.minRoughness) || !close(expected.minCosine, actual.minCosine))
        return "kLtcMinRoughness or kLtcMinCosine differ from the fit's";
    for (size_t i = 0; i < expected.inverse.size(); ++i)
        for (int k = 0; k < 4; ++k) {
            const char* which = nullptr;
            double e = 0, a = 0;
            if (!close(expected.inverse[i][k], actual.inverse[i][k]))
                which = "kLtcInverse", e = expected.inverse[i][k], a = actual.inverse[i][k];
            else if (!close(expected.magnitude[i][k], actual.magnitude[i][k]))
                which = "kLtcMagnitude", e = expected.magnitude[i][k], a = actual.magnitude[i][k];
            if (which)
                return std::string(which) + "[" + std::to_string(i) + "] (roughness row " +
                       std::to_string(i / expected.size) + ", cosine column " + std::to_string(i % expected.size) +
                       ") component " + std::to_string(k) + " is " + number(a) + ", the fit makes " + number(e);
        }
    return "";
}

void lookup(const ShaderTable& table, double roughness, double cosTheta, std::array<double, 4>& inverse,
            std::array<double, 4>& magnitude) {
    double last = table.size - 1;
    double x = std::clamp((roughness - table.minRoughness) / (1.0 - table.minRoughness), 0.0, 1.0) * last;
    double y = std::sqrt(std::clamp(1.0 - std::max(cosTheta, table.minCosine), 0.0, 1.0)) * last;
    int x0 = std::min(int(x), table.size - 2);
    int y0 = std::min(int(y), table.size - 2);
    double fx = x - x0, fy = y - y0;
    size_t i00 = size_t(x0) * table.size + y0, i10 = i00 + table.size;
    for (int k = 0; k < 4; ++k) {
        auto bilinear = [&](const std::vector<std::array<double, 4>>& t) {
            double low = t[i00][k] + (t[i00 + 1][k] - t[i00][k]) * fy;
            double high = t[i10][k] + (t[i10 + 1][k] - t[i10][k]) * fy;
            return low + (high - low) * fx;
        };
        inverse[k] = bilinear(table.inverse);
        magnitude[k] = bilinear(table.magnitude);
    }
}

}  // namespace facet::ltc
