#include "QuadReference.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

namespace facet::test {

using ltc::cross;
using ltc::dot;
using ltc::kPi;
using ltc::length;
using ltc::normalize;

namespace {

/// The frame (t1, t2, n) of quad_light.slang's quadShadingFrame.
struct Frame {
    Vec3 t1, t2, n;
    Vec3 toLocal(Vec3 d) const { return {dot(t1, d), dot(t2, d), dot(n, d)}; }
    Vec3 toWorld(Vec3 l) const { return t1 * l.x + t2 * l.y + n * l.z; }
};

Frame shadingFrame(Vec3 n, Vec3 wo) {
    Vec3 t = wo - n * dot(n, wo);
    if (dot(t, t) < 1e-10) t = std::abs(n.x) < 0.9 ? cross(n, {1, 0, 0}) : cross(n, {0, 1, 0});
    Vec3 t1 = normalize(t);
    return {t1, cross(n, t1), n};
}

double alphaOf(double roughness) {
    double r = std::clamp(roughness, 0.0, 1.0);
    return std::max(r * r, 0.002);  // bxdf.slang roughnessToAlpha
}

double schlick(double f0, double vDotH) {
    double m = std::clamp(1.0 - vDotH, 0.0, 1.0);
    return f0 + (1.0 - f0) * m * m * m * m * m;
}

/// f(wi, wo) * cos for the case, per channel, in local coordinates (bxdf.slang's formulas).
std::array<double, 3> brdfCosine(const QuadCase& c, Vec3 wi, Vec3 wo) {
    if (wi.z <= 0) return {0, 0, 0};
    if (c.bxdf == QuadBxdf::Lambertian) return {wi.z / kPi, wi.z / kPi, wi.z / kPi};
    ltc::Ggx ggx{alphaOf(c.roughness)};
    double lobe = ggx.evalCosine(wi, wo);
    double vDotH = std::clamp(dot(wo, normalize(wi + wo)), 0.0, 1.0);
    if (c.bxdf == QuadBxdf::Ggx) {
        double f = schlick(c.metallic, vDotH) * lobe;
        return {f, f, f};
    }
    std::array<double, 3> out;
    for (int k = 0; k < 3; ++k) {
        double f0 = 0.04 + (kBaseColor[k] - 0.04) * c.metallic;
        double fresnel = schlick(f0, vDotH);
        double diffuse = (1.0 - fresnel) * kBaseColor[k] * (1.0 - c.metallic) / kPi * wi.z;
        out[k] = diffuse + fresnel * lobe;
    }
    return out;
}

/// A direction from the case's BRDF sampling strategy and its density: cosine for Lambertian, the GGX lobe
/// for Ggx, half of each for the metallic-roughness mix.
Vec3 sampleBrdf(const QuadCase& c, Vec3 wo, double u1, double u2) {
    ltc::Ggx ggx{alphaOf(c.roughness)};
    if (c.bxdf == QuadBxdf::Lambertian) return ltc::sampleCosine(u1, u2);
    if (c.bxdf == QuadBxdf::Ggx) return ggx.sample(wo, u1, u2);
    return u1 < 0.5 ? ltc::sampleCosine(u1 * 2.0, u2) : ggx.sample(wo, (u1 - 0.5) * 2.0, u2);
}

double brdfPdf(const QuadCase& c, Vec3 wi, Vec3 wo) {
    ltc::Ggx ggx{alphaOf(c.roughness)};
    double cosine = wi.z > 0 ? wi.z / kPi : 0.0;
    if (c.bxdf == QuadBxdf::Lambertian) return cosine;
    if (c.bxdf == QuadBxdf::Ggx) return ggx.pdf(wi, wo);
    return 0.5 * cosine + 0.5 * ggx.pdf(wi, wo);
}

/// Where the ray from p along w meets the one-sided parallelogram (front side only), as the solid-angle
/// density of uniform area sampling there; 0 for a miss.
double areaPdfAlong(const QuadCase& c, Vec3 p, Vec3 w) {
    Vec3 u = c.corners[1] - c.corners[0], v = c.corners[3] - c.corners[0];
    Vec3 nl = cross(u, v);
    double area = length(nl);
    double facing = dot(w, nl);
    if (facing >= 0) return 0;  // parallel or from behind
    double t = dot(c.corners[0] - p, nl) / facing;
    if (t <= 0) return 0;
    Vec3 hit = p + w * t - c.corners[0];
    double uu = dot(u, u), uv = dot(u, v), vv = dot(v, v), hu = dot(hit, u), hv = dot(hit, v);
    double det = uu * vv - uv * uv;
    double s = (hu * vv - hv * uv) / det, q = (hv * uu - hu * uv) / det;
    if (s < 0 || s > 1 || q < 0 || q > 1) return 0;
    double cosLight = -facing / area;  // w is a unit vector
    return t * t / (cosLight * area);
}

/// A stratified jittered point of an n x n grid (a fixed LCG, so runs repeat).
struct Stratified {
    uint64_t state = 0x9E3779B97F4A7C15ull;
    double next() {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return double(state >> 11) * (1.0 / 9007199254740992.0);
    }
};

}  // namespace

std::array<Vec3, 4> parallelogram(Vec3 origin, Vec3 u, Vec3 v) { return {origin, origin + u, origin + u + v, origin + v}; }

double squareFormFactor(double halfSide, double height) {
    double x = halfSide / height;
    double s = x / std::sqrt(1.0 + x * x);
    return 4.0 / kPi * s * std::atan(s);
}

std::array<double, 3> monteCarlo(const QuadCase& c, unsigned samples) {
    Frame frame = shadingFrame(c.normal, c.wo);
    Vec3 wo = frame.toLocal(c.wo);
    Vec3 u = c.corners[1] - c.corners[0], v = c.corners[3] - c.corners[0];
    Vec3 nl = cross(u, v);
    double area = length(nl);
    unsigned side = unsigned(std::sqrt(double(samples)));
    Stratified random;
    std::array<double, 3> sum{0, 0, 0};
    auto add = [&](Vec3 wiWorld) {
        Vec3 wi = frame.toLocal(wiWorld);
        double pa = areaPdfAlong(c, c.position, wiWorld);
        if (pa <= 0) return;
        double pb = brdfPdf(c, wi, wo);
        std::array<double, 3> f = brdfCosine(c, wi, wo);
        for (int k = 0; k < 3; ++k) sum[k] += f[k] * c.radiance / (pa + pb);
    };
    for (unsigned i = 0; i < side; ++i)
        for (unsigned j = 0; j < side; ++j) {
            double u1 = (i + random.next()) / side, u2 = (j + random.next()) / side;
            // Area sampling: a point of the parallelogram, the direction to it.
            Vec3 x = c.corners[0] + u * u1 + v * u2;
            Vec3 d = x - c.position;
            if (dot(d, nl) < 0 && area > 0) add(normalize(d));
            // BRDF sampling: a direction, kept when it meets the light's front.
            Vec3 w = sampleBrdf(c, wo, u1, u2);
            if (w.z > 0) add(frame.toWorld(w));
        }
    double n = double(side) * side;
    return {sum[0] / n, sum[1] / n, sum[2] / n};
}

std::array<double, 3> ltcReplica(const QuadCase& c, const ltc::ShaderTable& table) {
    Vec3 lightNormal = cross(c.corners[1] - c.corners[0], c.corners[3] - c.corners[0]);
    if (dot(c.position - c.corners[0], lightNormal) <= 0) return {0, 0, 0};
    auto localCorners = [&](const Frame& frame) {
        std::array<Vec3, 4> local;
        for (int i = 0; i < 4; ++i) local[i] = frame.toLocal(c.corners[i] - c.position);
        return local;
    };
    Vec3 formFactor = ltc::clippedVectorIntegral(localCorners(shadingFrame(c.normal, {0, 0, 0})));
    double cosineIntegral = std::max(formFactor.z, 0.0);
    if (c.bxdf == QuadBxdf::Lambertian) return {cosineIntegral * c.radiance, cosineIntegral * c.radiance, cosineIntegral * c.radiance};

    std::array<double, 4> inv, mag;
    ltc::lookup(table, c.roughness, dot(c.normal, c.wo), inv, mag);
    std::array<Vec3, 4> local = localCorners(shadingFrame(c.normal, c.wo));
    for (Vec3& p : local) p = {inv[0] * p.x + inv[1] * p.z, p.y, inv[2] * p.x + inv[3] * p.z};
    double integral = ltc::clippedCosineIntegral(local) * c.radiance;
    if (c.bxdf == QuadBxdf::Ggx) {
        double s = integral * (c.metallic * mag[0] + mag[1]);
        return {s, s, s};
    }
    // The diffuse (1 - F) at the mean incident direction, in the normal's frame (the frame does not matter:
    // only dot products with wo follow).
    Frame normalFrame = shadingFrame(c.normal, {0, 0, 0});
    Vec3 mean = formFactor.z > 0 ? normalize(normalFrame.toWorld(formFactor)) : Vec3{0, 0, 0};
    double vDotH = std::clamp(dot(c.wo, normalize(mean + c.wo)), 0.0, 1.0);
    std::array<double, 3> out;
    for (int k = 0; k < 3; ++k) {
        double f0 = 0.04 + (kBaseColor[k] - 0.04) * c.metallic;
        double diffuse = (1.0 - schlick(f0, vDotH)) * kBaseColor[k] * (1.0 - c.metallic);
        out[k] = diffuse * cosineIntegral * c.radiance + integral * (f0 * mag[0] + mag[1]);
    }
    return out;
}

std::string ltcTableSource() {
    std::ifstream in(std::string(FACET_SOURCE_DIR) + "/shaderlib/lights/quad_light_ltc_table.slang", std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace facet::test
