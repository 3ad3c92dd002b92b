// The CPU side of the quad light: the fit tool's math (polygon integral, GGX lobe, LTC distributions), the
// table in quad_light_ltc_table.slang (readable, what the fit makes at its grid points, close to the lobe), and
// the shader's algorithm replicated in double against Monte Carlo of the BRDFs over each test quad.
#include <gtest/gtest.h>

#include <cmath>

#include "LtcFit.h"
#include "LtcTable.h"
#include "QuadReference.h"

namespace facet::test {
namespace {

using namespace ltc;

/// Corners of `c` relative to its point in a frame with the normal +z (the normal is +y in every such case).
std::array<Vec3, 4> localOf(const QuadCase& c) {
    std::array<Vec3, 4> local;
    for (int i = 0; i < 4; ++i) {
        Vec3 d = c.corners[i] - c.position;
        local[i] = {d.x, -d.z, d.y};  // (x, y, z) world -> (x, -z, y): right-handed with y up as +z
    }
    return local;
}

const QuadCase& caseNamed(const std::vector<QuadCase>& cases, const std::string& name) {
    for (const QuadCase& c : cases)
        if (c.name == name) return c;
    ADD_FAILURE() << "no case " << name;
    return cases.front();
}

TEST(QuadPolygon, SquareAboveMatchesClosedForm) {
    // Lambert's edge sum against the rectangle form factor formula, for squares small to nearly a half space.
    for (double half : {0.1, 0.5, 1.0, 3.0, 50.0})
        for (double height : {0.25, 1.0, 2.0}) {
            QuadCase c;
            c.corners = parallelogram({-half, height, -half}, {2 * half, 0, 0}, {0, 0, 2 * half});
            EXPECT_NEAR(clippedCosineIntegral(localOf(c)), squareFormFactor(half, height), 1e-12)
                << "half side " << half << ", height " << height;
        }
    EXPECT_NEAR(squareFormFactor(1e6, 1.0), 1.0, 1e-5);  // the closed form itself: a half space is 1
}

TEST(QuadPolygon, WindingDecidesTheSide) {
    QuadCase c;
    c.corners = parallelogram({-1, 2, -1}, {2, 0, 0}, {0, 0, 2});
    std::array<Vec3, 4> front = localOf(c);
    std::array<Vec3, 4> back = {front[0], front[3], front[2], front[1]};
    EXPECT_GT(clippedCosineIntegral(front), 0.1);
    EXPECT_EQ(clippedCosineIntegral(back), 0.0);
    EXPECT_NEAR(clippedVectorIntegral(back).z, -clippedVectorIntegral(front).z, 1e-12);
}

TEST(QuadPolygon, HorizonCrossingMatchesMonteCarlo) {
    // Below the horizon nothing may count: the clipped integral against Monte Carlo of the cosine.
    std::vector<QuadCase> cases = quadTestCases();
    for (const char* name : {"lambert_horizon_crossing", "lambert_oblique"}) {
        const QuadCase& c = caseNamed(cases, name);
        double exact = clippedCosineIntegral(localOf(c)) * c.radiance;
        double estimate = monteCarlo(c, 1 << 20)[0];
        EXPECT_NEAR(exact, estimate, 2e-3 * estimate) << name;
        // Unclipped, the below-horizon half would subtract: the clip must matter for this case.
        if (std::string(name) == "lambert_horizon_crossing") {
            EXPECT_GT(exact, 0.05);
        }
    }
}

TEST(GgxLobe, MagnitudeMatchesClosedFormAtAlphaOne) {
    // alpha = 1, normal view: D = 1 / pi, V = 0.5 / (1 + n.l), so the albedo is 1 - ln 2.
    double magnitude, fresnel;
    Vec3 mean;
    lobeMoments(Ggx{1.0}, {0, 0, 1}, 1 << 16, magnitude, fresnel, mean);
    EXPECT_NEAR(magnitude, 1.0 - std::log(2.0), 1e-4);
    EXPECT_NEAR(mean.x, 0.0, 1e-3);
    // A smooth lobe at normal incidence reflects (nearly) everything; Fresnel's weight is zero there.
    lobeMoments(Ggx{0.002}, {0, 0, 1}, 1 << 14, magnitude, fresnel, mean);
    EXPECT_NEAR(magnitude, 1.0, 1e-3);
    EXPECT_NEAR(fresnel, 0.0, 1e-6);
}

TEST(Ltc, DistributionIsNormalized) {
    // Integrate the density over the sphere on a (cos theta, phi) grid, for a sheared, stretched M.
    Ltc ltc = Ltc::fromMatrix(ltcMatrix(0.3, 0.6, 0.2, 0.5));
    double sum = 0;
    const int n = 1200;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            double z = -1.0 + 2.0 * (i + 0.5) / n, phi = 2.0 * kPi * (j + 0.5) / n;
            double r = std::sqrt(1.0 - z * z);
            sum += ltc.eval({r * std::cos(phi), r * std::sin(phi), z});
        }
    EXPECT_NEAR(sum * 4.0 * kPi / (double(n) * n), 1.0, 1e-2);
}

TEST(Ltc, PolygonIntegralIsTheTransformedCosineIntegral) {
    // The property the shader relies on: the LTC's mass over a polygon P is the clipped cosine integral of
    // M^-1 P. Monte Carlo: the fraction of LTC samples that land in P.
    Ltc ltc = Ltc::fromMatrix(ltcMatrix(0.4, 0.3, -0.1, 0.6));
    std::array<Vec3, 4> quad = {Vec3{0.2, -0.5, 1.0}, Vec3{1.2, -0.5, 0.6}, Vec3{1.2, 0.6, 0.6}, Vec3{0.2, 0.6, 1.0}};
    std::array<Vec3, 4> transformed;
    for (int i = 0; i < 4; ++i) transformed[i] = mul(ltc.inv, quad[i]);
    double closed = clippedCosineIntegral(transformed);
    if (closed == 0.0) {  // wound the other way from the origin: the same quad reversed
        std::swap(quad[1], quad[3]);
        std::swap(transformed[1], transformed[3]);
        closed = clippedCosineIntegral(transformed);
    }
    Vec3 n = cross(quad[1] - quad[0], quad[3] - quad[0]);
    const unsigned samples = 1 << 18;
    unsigned inside = 0;
    for (unsigned i = 0; i < samples; ++i) {
        double u1, u2;
        hammersley(i, samples, u1, u2);
        Vec3 w = ltc.sample(u1, u2);
        double t = dot(quad[0], n) / dot(w, n);
        if (t <= 0) continue;
        Vec3 hit = w * t;
        int positive = 0, negative = 0;  // inside a convex polygon: the same side of every edge
        for (int e = 0; e < 4; ++e) {
            double side = dot(cross(quad[(e + 1) & 3] - quad[e], hit - quad[e]), n);
            positive += side >= 0;
            negative += side <= 0;
        }
        inside += positive == 4 || negative == 4;
    }
    EXPECT_GT(closed, 0.05);
    EXPECT_NEAR(closed, double(inside) / samples, 3e-3);
}

/// A coarse, quick fit: the text tests need a table's shape, not its accuracy.
LtcTable quickFit(int size) {
    FitOptions options;
    options.size = size;
    options.fitSamples = 64;
    options.magnitudeSamples = 256;
    options.errorSamples = 64;
    return fitTable(options);
}

TEST(LtcTableText, RoundTripsAndRefusesMissingMarkers) {
    LtcTable table = quickFit(3);
    std::string file = "before\n" + std::string(kBeginMarker) + "\nold\n" + kEndMarker + "\nafter\n";
    Result<std::string> spliced = spliceTable(file, formatTable(table));
    ASSERT_TRUE(spliced.ok()) << spliced.message();
    EXPECT_EQ(spliced.value().rfind("before\n", 0), 0u);
    EXPECT_NE(spliced.value().find("\nafter\n"), std::string::npos);
    Result<ShaderTable> parsed = parseTable(spliced.value());
    ASSERT_TRUE(parsed.ok()) << parsed.message();
    EXPECT_EQ(compareTables(shaderTableOf(table), parsed.value(), 1e-6), "");
    // A changed number is found and named.
    ShaderTable changed = parsed.value();
    changed.inverse[4][1] += 0.01;
    EXPECT_NE(compareTables(shaderTableOf(table), changed, 1e-6).find("kLtcInverse[4]"), std::string::npos);
    EXPECT_FALSE(spliceTable("no markers here", formatTable(table)).ok());
    EXPECT_FALSE(parseTable("no markers here").ok());
}

TEST(LtcTableText, TheModuleIsTheSectionUnderItsModuleName) {
    LtcTable table = quickFit(2);
    const std::string module = formatModule(table);
    const std::string section = formatTable(table);
    // What quad_light.slang imports: the comment, the declaration, then exactly the section.
    EXPECT_NE(module.find(std::string("\nmodule ") + kModuleName + ";\n"), std::string::npos);
    ASSERT_GE(module.size(), section.size());
    EXPECT_EQ(module.substr(module.size() - section.size()), section);
    Result<ShaderTable> parsed = parseTable(module);
    ASSERT_TRUE(parsed.ok()) << parsed.message();
    EXPECT_EQ(compareTables(shaderTableOf(table), parsed.value(), 1e-6), "");
    // The file in the tree is such a module.
    EXPECT_EQ(ltcTableSource().rfind("// Generated by facet-fit-ltc --write", 0), 0u);
    EXPECT_NE(ltcTableSource().find("\nmodule quad_light_ltc_table;\n"), std::string::npos);
}

TEST(LtcTableInShader, HoldsTheFitsMagnitudesAndCloseLobes) {
    Result<ShaderTable> table = parseTable(ltcTableSource());
    ASSERT_TRUE(table.ok()) << table.message();
    FitOptions options;  // the defaults are what --write uses
    ASSERT_EQ(table.value().size, options.size);
    // At grid points the interpolation returns the stored fit: its magnitudes must be the lobe's, and the
    // LTC built from the stored M^-1 must be close to the normalized lobe (L1 distance, of 2).
    for (int r : {0, options.size / 3, options.size - 1})
        for (int c : {0, options.size / 2, options.size - 3}) {
            double roughness = gridRoughness(options, r), cosine = gridCosine(options, c);
            Ggx ggx{roughness * roughness};
            Vec3 wo{std::sqrt(1 - cosine * cosine), 0, cosine};
            double magnitude, fresnel;
            Vec3 mean;
            lobeMoments(ggx, wo, 1 << 15, magnitude, fresnel, mean);
            std::array<double, 4> inv, mag;
            lookup(table.value(), roughness, cosine, inv, mag);
            EXPECT_NEAR(mag[0] + mag[1], magnitude, 2e-3) << "r " << roughness << " cos " << cosine;
            EXPECT_NEAR(mag[1], fresnel, 2e-3) << "r " << roughness << " cos " << cosine;
            Mat3 inverse;
            inverse.m[0][0] = inv[0], inverse.m[0][2] = inv[1], inverse.m[2][0] = inv[2], inverse.m[2][2] = inv[3];
            Ltc ltc = Ltc::fromMatrix(ltc::inverse(inverse));
            double l1 = l1Distance(ltc, ggx, wo, magnitude, 1 << 14);
            EXPECT_LT(l1, cosine > 0.5 ? 0.12 : 0.4) << "r " << roughness << " cos " << cosine;
        }
}

TEST(QuadReplica, MatchesMonteCarloOfTheBrdfs) {
    // The shader's algorithm in double: exact for Lambertian (to Monte Carlo noise); the LTC's approximation
    // error for GGX and the metallic-roughness mix, measured here and bounded (docs/quad-light.md).
    Result<ShaderTable> table = parseTable(ltcTableSource());
    ASSERT_TRUE(table.ok()) << table.message();
    for (const QuadCase& c : quadTestCases()) {
        std::array<double, 3> replica = ltcReplica(c, table.value());
        std::array<double, 3> reference = monteCarlo(c, 1 << 18);
        double tolerance = c.bxdf == QuadBxdf::Lambertian ? 4e-3 : 0.08;
        for (int k = 0; k < 3; ++k) {
            double scale = std::max(reference[k], 1e-3);
            EXPECT_NEAR(replica[k], reference[k], tolerance * scale + 1e-4)
                << c.name << " channel " << k << ": relative error " << (replica[k] - reference[k]) / scale;
        }
        std::printf("%-34s replica %.5f  monte carlo %.5f  relative %+.4f\n", c.name.c_str(), replica[0],
                    reference[0], (replica[0] - reference[0]) / std::max(reference[0], 1e-9));
    }
}

}  // namespace
}  // namespace facet::test
