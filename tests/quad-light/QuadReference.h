#pragma once
// Independent CPU references for the quad light: a closed form for a square straight above the point, Monte
// Carlo integration of the BRDFs of bxdf.slang over a quad, and a double-precision replica of the shader's
// LTC evaluation (the same algorithm and the table read from quad_light.slang), to tell the GPU's float
// error from the LTC's approximation error.
#include <array>
#include <string>
#include <vector>

#include "LtcMath.h"
#include "LtcTable.h"

namespace facet::test {

using ltc::Vec3;

/// The BxDF a case evaluates (the kind code of tests/quad-light/shaders/quad_eval.slang).
enum class QuadBxdf { Lambertian = 0, Ggx = 1, MetallicRoughness = 2 };

/// One shading situation: a parallelogram light (corners[2] = corners[1] + corners[3] - corners[0]) and a point.
struct QuadCase {
    std::string name;
    std::array<Vec3, 4> corners;
    Vec3 position, normal, wo;
    QuadBxdf bxdf = QuadBxdf::Lambertian;
    double roughness = 0.5;
    double metallic = 0;  ///< for Ggx: the (grey) f0
    double radiance = 1;
};

/// The base color the shader's MetallicRoughness cases use.
constexpr std::array<double, 3> kBaseColor = {0.8, 0.5, 0.2};

/// The rectangle with corners in the order QuadLight expects (emitting along cross(u, v)).
std::array<Vec3, 4> parallelogram(Vec3 origin, Vec3 u, Vec3 v);

/// The form factor (integral of cos / pi) of a square of half side `a` centred at height h straight above
/// the point, facing it: (4 / pi) * X / sqrt(1 + X^2) * atan(X / sqrt(1 + X^2)), X = a / h.
double squareFormFactor(double halfSide, double height);

/// The case's outgoing radiance by Monte Carlo: area sampling and BRDF sampling combined by the balance
/// heuristic, `samples` of each on a stratified grid. Per color channel.
std::array<double, 3> monteCarlo(const QuadCase& c, unsigned samples);

/// The shader's computation of the case, in double, from the table parsed out of quad_light_ltc_table.slang.
std::array<double, 3> ltcReplica(const QuadCase& c, const ltc::ShaderTable& table);

/// The text of the generated LTC table module quad_light.slang imports (from the source tree).
std::string ltcTableSource();

}  // namespace facet::test

namespace facet::test {

/// The cases every numeric test runs (CPU replica and GPU alike): Lambertian squares straight above (closed
/// form), oblique and horizon-crossing quads, a light seen from behind, GGX and metallic-roughness lobes at
/// several roughnesses and view angles.
std::vector<QuadCase> quadTestCases();

}  // namespace facet::test
