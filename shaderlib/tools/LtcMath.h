#pragma once
// The math shared by the LTC fit (fit_ltc.cpp) and the quad-light tests: small vectors and matrices, the GGX
// lobe exactly as shaderlib/brdf/bxdf.slang evaluates it, linearly transformed cosine distributions, and
// the polygon cosine integral (the same clip-and-edge-sum algorithm as quad_light.slang). All in double.
#include <array>
#include <cmath>

namespace facet::ltc {

/// pi, in double.
constexpr double kPi = 3.14159265358979323846;

/// A 3-vector.
struct Vec3 {
    double x = 0, y = 0, z = 0;
};

/// Component-wise and scalar arithmetic.
inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline Vec3 operator*(double s, Vec3 a) { return a * s; }
/// Dot product.
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
/// Cross product.
inline Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
/// Euclidean length.
inline double length(Vec3 a) { return std::sqrt(dot(a, a)); }
/// a / |a|.
inline Vec3 normalize(Vec3 a) { return a * (1.0 / length(a)); }

/// A 3x3 matrix, m[row][col].
struct Mat3 {
    double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
};

/// Matrix times column vector.
Vec3 mul(const Mat3& a, Vec3 v);
/// Matrix product.
Mat3 mul(const Mat3& a, const Mat3& b);
/// Determinant.
double determinant(const Mat3& a);
/// Inverse (the caller ensures it is regular).
Mat3 inverse(const Mat3& a);

/// The GGX lobe of bxdf.slang at roughness alpha (= perceptual roughness squared), in the frame with the
/// normal along +z. All functions return 0 below either horizon.
struct Ggx {
    double alpha;
    /// The normal distribution D(h).
    double distribution(double cosThetaH) const;
    /// The height-correlated Smith visibility V = G2 / (4 |n.l| |n.v|).
    double visibility(double cosL, double cosV) const;
    /// f(wi, wo) * cos(theta_i) with f0 = 1 (no Fresnel): D * V * n.l.
    double evalCosine(Vec3 wi, Vec3 wo) const;
    /// (1 - wo.h)^5, Schlick's Fresnel weight: F = f0 + (1 - f0) * weight.
    static double fresnelWeight(Vec3 wi, Vec3 wo);
    /// A direction wi drawn from D(h) cos(theta_h) reflected about h, for uniforms u1, u2 in [0, 1).
    Vec3 sample(Vec3 wo, double u1, double u2) const;
    /// The density (solid angle) of sample(): D(h) cos(theta_h) / (4 |wo.h|).
    double pdf(Vec3 wi, Vec3 wo) const;
};

/// A linearly transformed cosine: the clamped cosine lobe max(z, 0) / pi pushed through M.
struct Ltc {
    Mat3 m;
    Mat3 inv;
    double detInv = 1;
    /// Builds the distribution of M (stores M^-1 and |det M^-1|).
    static Ltc fromMatrix(const Mat3& m);
    /// The density at the unit direction w.
    double eval(Vec3 w) const;
    /// A direction drawn from the density, for uniforms u1, u2 in [0, 1).
    Vec3 sample(double u1, double u2) const;
};

/// A cosine-distributed direction about +z.
Vec3 sampleCosine(double u1, double u2);

/// The vector form factor of the quad v (vertices relative to the point, normal +z) clipped to z >= 0:
/// Lambert's edge sum / 2 pi, z positive when the quad's front faces the point (see clippedCosineIntegral).
Vec3 clippedVectorIntegral(const std::array<Vec3, 4>& v);

/// The integral of max(cos theta, 0) / pi over the quad v (vertices relative to the point, normal +z),
/// clipped to z >= 0 and summed with Lambert's edge formula; positive when the quad's front
/// (cross(v1 - v0, v3 - v0) pointing at the origin) faces the point, clamped at 0.
double clippedCosineIntegral(const std::array<Vec3, 4>& v);

/// The i-th point of a 2D low-discrepancy set of n points (Hammersley with a scrambling offset), in [0,1)^2.
void hammersley(unsigned i, unsigned n, double& u1, double& u2);

}  // namespace facet::ltc
