#include "LtcMath.h"

#include <algorithm>

namespace facet::ltc {

Vec3 mul(const Mat3& a, Vec3 v) {
    return {a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z, a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
            a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z};
}

Mat3 mul(const Mat3& a, const Mat3& b) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            r.m[i][j] = 0;
            for (int k = 0; k < 3; ++k) r.m[i][j] += a.m[i][k] * b.m[k][j];
        }
    return r;
}

double determinant(const Mat3& a) {
    const auto& m = a.m;
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

Mat3 inverse(const Mat3& a) {
    const auto& m = a.m;
    double inv = 1.0 / determinant(a);
    Mat3 r;
    r.m[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) * inv;
    r.m[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * inv;
    r.m[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * inv;
    r.m[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) * inv;
    r.m[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * inv;
    r.m[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * inv;
    r.m[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) * inv;
    r.m[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * inv;
    r.m[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * inv;
    return r;
}

double Ggx::distribution(double cosThetaH) const {
    if (cosThetaH <= 0) return 0;
    double a2 = alpha * alpha;
    double d = cosThetaH * cosThetaH * (a2 - 1.0) + 1.0;
    return a2 / (kPi * d * d);
}

double Ggx::visibility(double cosL, double cosV) const {
    if (cosL <= 0 || cosV <= 0) return 0;
    double a2 = alpha * alpha;
    double gv = cosL * std::sqrt(cosV * cosV * (1.0 - a2) + a2);
    double gl = cosV * std::sqrt(cosL * cosL * (1.0 - a2) + a2);
    return 0.5 / (gv + gl);
}

double Ggx::evalCosine(Vec3 wi, Vec3 wo) const {
    if (wi.z <= 0 || wo.z <= 0) return 0;
    Vec3 h = normalize(wi + wo);
    return distribution(h.z) * visibility(wi.z, wo.z) * wi.z;
}

double Ggx::fresnelWeight(Vec3 wi, Vec3 wo) {
    Vec3 h = normalize(wi + wo);
    double m = std::clamp(1.0 - dot(wo, h), 0.0, 1.0);
    double m2 = m * m;
    return m2 * m2 * m;
}

Vec3 Ggx::sample(Vec3 wo, double u1, double u2) const {
    double a2 = alpha * alpha;
    double cosH = std::sqrt((1.0 - u1) / (1.0 + (a2 - 1.0) * u1));
    double sinH = std::sqrt(std::max(0.0, 1.0 - cosH * cosH));
    double phi = 2.0 * kPi * u2;
    Vec3 h{sinH * std::cos(phi), sinH * std::sin(phi), cosH};
    return 2.0 * dot(wo, h) * h - wo;
}

double Ggx::pdf(Vec3 wi, Vec3 wo) const {
    Vec3 h = normalize(wi + wo);
    double oh = std::abs(dot(wo, h));
    if (oh <= 0) return 0;
    return distribution(h.z) * h.z / (4.0 * oh);
}

Ltc Ltc::fromMatrix(const Mat3& m) {
    Ltc l;
    l.m = m;
    l.inv = inverse(m);
    l.detInv = std::abs(determinant(l.inv));
    return l;
}

double Ltc::eval(Vec3 w) const {
    Vec3 o = mul(inv, w);
    double len = length(o);
    double cosine = o.z / len;
    if (cosine <= 0) return 0;
    // Density of the transformed lobe: D_o(M^-1 w / |M^-1 w|) times the Jacobian |det M^-1| / |M^-1 w|^3.
    return cosine / kPi * detInv / (len * len * len);
}

Vec3 Ltc::sample(double u1, double u2) const { return normalize(mul(m, sampleCosine(u1, u2))); }

Vec3 sampleCosine(double u1, double u2) {
    double r = std::sqrt(u1);
    double phi = 2.0 * kPi * u2;
    return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1.0 - u1))};
}

namespace {

/// Lambert's term for the arc a -> b (see quadEdgeIntegral in quad_light.slang): the arc's angle times the
/// unit normal of its plane.
Vec3 edgeIntegral(Vec3 a, Vec3 b) {
    Vec3 ua = normalize(a);
    Vec3 ub = normalize(b);
    Vec3 c = cross(ua, ub);
    double s = length(c);
    if (s < 1e-12) return {0, 0, 0};
    return c * (std::atan2(s, dot(ua, ub)) / s);
}

}  // namespace

Vec3 clippedVectorIntegral(const std::array<Vec3, 4>& v) {
    std::array<Vec3, 8> clipped;
    int count = 0;
    for (int i = 0; i < 4; ++i) {
        Vec3 a = v[i];
        Vec3 b = v[(i + 1) & 3];
        if (a.z >= 0) clipped[count++] = a;
        if ((a.z >= 0) != (b.z >= 0)) clipped[count++] = a + (b - a) * (a.z / (a.z - b.z));
    }
    Vec3 sum{0, 0, 0};
    for (int j = 0; j < count; ++j) sum = sum + edgeIntegral(clipped[(j + 1) % count], clipped[j]);
    return sum * (1.0 / (2.0 * kPi));
}

double clippedCosineIntegral(const std::array<Vec3, 4>& v) { return std::max(clippedVectorIntegral(v).z, 0.0); }

void hammersley(unsigned i, unsigned n, double& u1, double& u2) {
    unsigned bits = i;
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    u1 = (double(i) + 0.5) / double(n);
    u2 = double(bits) * (1.0 / 4294967296.0);
}

}  // namespace facet::ltc
