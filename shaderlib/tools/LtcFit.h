#pragma once
// The LTC fit of the GGX lobe (docs/quad-light.md): for each (roughness, view cosine) of a grid, the matrix
// M whose transformed cosine best matches the normalized lobe f * cos / A(wo), plus the lobe's magnitude
// and Fresnel terms. Deterministic: the same options give the same table, bit for bit.
#include <vector>

#include "LtcMath.h"

namespace facet::ltc {

/// How the grid is laid out and how hard the fit works.
struct FitOptions {
    int size = 16;                    ///< grid points per axis (roughness x view cosine)
    double minRoughness = 0.04472136;  ///< first row: sqrt(bxdf.slang kMinAlpha = 0.002), alpha = r^2
    double minCosine = 0.02;          ///< view cosines below this use this one's fit
    unsigned fitSamples = 512;        ///< samples per distribution in the fit's error estimate
    unsigned magnitudeSamples = 16384;  ///< samples for the magnitude, Fresnel and mean direction
    unsigned errorSamples = 8192;     ///< samples per distribution for the reported error
};

/// One fitted grid point.
struct LtcCell {
    double roughness = 0;  ///< perceptual roughness
    double cosTheta = 0;   ///< view cosine
    Mat3 m;                ///< the fitted M (frame: view in the x-z plane, normal +z)
    double inv[4] = {1, 0, 0, 1};  ///< M^-1 as (m00, m02, m20, m22) / m11, what the shader stores
    double magnitude = 0;  ///< A + B: the lobe's directional albedo for f0 = 1
    double fresnel = 0;    ///< B: the part weighted by Schlick's (1 - wo.h)^5
    double l1Error = 0;    ///< integral of |LTC - normalized lobe| over the sphere, in [0, 2]
};

/// The whole grid: cells[r * size + c].
struct LtcTable {
    FitOptions options;
    std::vector<LtcCell> cells;
};

/// The perceptual roughness of row r.
double gridRoughness(const FitOptions& options, int r);
/// The view cosine of column c (uniform in sqrt(1 - cos)).
double gridCosine(const FitOptions& options, int c);

/// Fits every cell (rows from rough to smooth, each row from normal to grazing, each fit starting from its
/// neighbour's).
LtcTable fitTable(const FitOptions& options);

/// The magnitude terms and mean lobe direction at (alpha, wo): A + B, B, and the normalized mean direction.
void lobeMoments(const Ggx& ggx, Vec3 wo, unsigned samples, double& magnitude, double& fresnel, Vec3& mean);

/// The fitted M for parameters (a, c, b) in the frame of the mean direction at angle phi from +z in x-z.
Mat3 ltcMatrix(double a, double c, double b, double phi);

/// The integral of |ltc - lobe / magnitude| over the sphere (multiple importance sampling of both).
double l1Distance(const Ltc& ltc, const Ggx& ggx, Vec3 wo, double magnitude, unsigned samples);

}  // namespace facet::ltc
