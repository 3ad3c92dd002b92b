#pragma once
// The LTC table as text: the generated module shaderlib/lights/quad_light_ltc_table.slang, whose table sits
// between the marker comments, written whole by facet-fit-ltc --write and read back (for --check and for the
// tests, which evaluate exactly the numbers the shader holds).
#include <string>
#include <vector>

#include "LtcFit.h"
#include "facet/common/Result.h"

namespace facet::ltc {

/// The first line of the generated section.
constexpr const char* kBeginMarker = "// BEGIN GENERATED LTC TABLE";
/// The last line of the generated section.
constexpr const char* kEndMarker = "// END GENERATED LTC TABLE";

/// The numbers of the table as the shader holds them (float precision, as printed).
struct ShaderTable {
    int size = 0;
    double minRoughness = 0;
    double minCosine = 0;
    std::vector<std::array<double, 4>> inverse;    ///< [r * size + c]: (m00, m02, m20, m22) / m11
    std::vector<std::array<double, 4>> magnitude;  ///< [r * size + c]: (A, B, 0, 0)
};

/// The name of the generated module, as quad_light.slang imports it.
constexpr const char* kModuleName = "quad_light_ltc_table";

/// The generated section (both marker lines included, each line ending in '\n').
std::string formatTable(const LtcTable& table);

/// The whole generated module: a comment saying what the table holds, `module quad_light_ltc_table;`, then
/// the section.
std::string formatModule(const LtcTable& table);

/// The shader-side numbers of a fitted table (what formatTable prints, before rounding).
ShaderTable shaderTableOf(const LtcTable& table);

/// `text` with its generated section replaced by `section`; an error if the markers are missing or repeated.
Result<std::string> spliceTable(const std::string& text, const std::string& section);

/// Parses the generated section of a text (the module formatModule writes).
Result<ShaderTable> parseTable(const std::string& text);

/// "" when the two tables agree to `tolerance` (relative, plus the same absolute amount), else the first
/// difference, named by its cell.
std::string compareTables(const ShaderTable& expected, const ShaderTable& actual, double tolerance);

/// A table value at (roughness, cosine) bilinearly interpolated exactly as quad_light.slang's ltcLookup.
void lookup(const ShaderTable& table, double roughness, double cosTheta, std::array<double, 4>& inverse,
            std::array<double, 4>& magnitude);

}  // namespace facet::ltc
