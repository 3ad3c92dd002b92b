#include "LtcFit.h"

#include <algorithm>
#include <array>
#include <functional>

namespace facet::ltc {

namespace {

constexpr int kDims = 4;
using Params = std::array<double, kDims>;  // (log a, log c, b, phi)

/// A minimal Nelder-Mead simplex search (reflection, expansion, contraction, shrink).
Params nelderMead(const std::function<double(const Params&)>& f, Params start, double step, int iterations) {
    std::array<Params, kDims + 1> p;
    std::array<double, kDims + 1> v;
    for (int i = 0; i <= kDims; ++i) {
        p[i] = start;
        if (i > 0) p[i][i - 1] += step;
        v[i] = f(p[i]);
    }
    for (int it = 0; it < iterations; ++it) {
        std::array<int, kDims + 1> order;
        for (int i = 0; i <= kDims; ++i) order[i] = i;
        std::sort(order.begin(), order.end(), [&](int a, int b) { return v[a] < v[b]; });
        int best = order[0], worst = order[kDims], second = order[kDims - 1];
        if (std::abs(v[worst] - v[best]) <= 1e-10 * (std::abs(v[best]) + 1e-12)) break;
        Params centroid{};
        for (int i = 0; i < kDims; ++i)
            for (int k = 0; k < kDims; ++k) centroid[k] += p[order[i]][k] / kDims;
        auto along = [&](double t) {
            Params q;
            for (int k = 0; k < kDims; ++k) q[k] = centroid[k] + t * (p[worst][k] - centroid[k]);
            return q;
        };
        Params reflected = along(-1.0);
        double fr = f(reflected);
        if (fr < v[best]) {
            Params expanded = along(-2.0);
            double fe = f(expanded);
            if (fe < fr) p[worst] = expanded, v[worst] = fe;
            else p[worst] = reflected, v[worst] = fr;
        } else if (fr < v[second]) {
            p[worst] = reflected, v[worst] = fr;
        } else {
            Params contracted = fr < v[worst] ? along(-0.5) : along(0.5);
            double fc = f(contracted);
            if (fc < std::min(fr, v[worst])) {
                p[worst] = contracted, v[worst] = fc;
            } else {
                for (int i = 1; i <= kDims; ++i) {
                    int j = order[i];
                    for (int k = 0; k < kDims; ++k) p[j][k] = p[best][k] + 0.5 * (p[j][k] - p[best][k]);
                    v[j] = f(p[j]);
                }
            }
        }
    }
    int best = int(std::min_element(v.begin(), v.end()) - v.begin());
    return p[best];
}

/// The fit's objective: the triangular discrimination integral of (ltc - target)^2 / (ltc + target), by
/// multiple importance sampling (balance heuristic) of the lobe and of the LTC with fixed point sets, so
/// the estimate is a smooth function of M.
double fitError(const Ltc& ltc, const Ggx& ggx, Vec3 wo, double magnitude, unsigned samples) {
    double sum = 0;
    auto term = [&](Vec3 w) {
        double target = ggx.evalCosine(w, wo) / magnitude;
        double model = ltc.eval(w);
        double mix = 0.5 * (ggx.pdf(w, wo) + model);
        if (mix <= 0 || model + target <= 0) return 0.0;
        double d = model - target;
        return d * d / (model + target) / mix;
    };
    for (unsigned i = 0; i < samples; ++i) {
        double u1, u2;
        hammersley(i, samples, u1, u2);
        sum += term(ggx.sample(wo, u1, u2));
        sum += term(ltc.sample(u1, u2));
    }
    return sum / (2.0 * samples);
}

}  // namespace

double gridRoughness(const FitOptions& options, int r) {
    return options.minRoughness + (1.0 - options.minRoughness) * double(r) / double(options.size - 1);
}

double gridCosine(const FitOptions& options, int c) {
    double t = double(c) / double(options.size - 1);
    return std::max(1.0 - t * t, options.minCosine);
}

void lobeMoments(const Ggx& ggx, Vec3 wo, unsigned samples, double& magnitude, double& fresnel, Vec3& mean) {
    magnitude = fresnel = 0;
    mean = {0, 0, 0};
    for (unsigned i = 0; i < samples; ++i) {
        double u1, u2;
        hammersley(i, samples, u1, u2);
        Vec3 wi = ggx.sample(wo, u1, u2);
        double pdf = ggx.pdf(wi, wo);
        if (wi.z <= 0 || pdf <= 0) continue;
        double w = ggx.evalCosine(wi, wo) / pdf;
        magnitude += w;
        fresnel += w * Ggx::fresnelWeight(wi, wo);
        mean = mean + wi * w;
    }
    magnitude /= samples;
    fresnel /= samples;
    mean = normalize(mean);
}

Mat3 ltcMatrix(double a, double c, double b, double phi) {
    // Columns X, Y, Z of the frame whose Z is the lobe's mean direction (in the x-z plane), times the
    // fitted shape [[a, 0, b], [0, c, 0], [0, 0, 1]].
    Mat3 frame;
    frame.m[0][0] = std::cos(phi), frame.m[0][1] = 0, frame.m[0][2] = std::sin(phi);
    frame.m[1][0] = 0, frame.m[1][1] = 1, frame.m[1][2] = 0;
    frame.m[2][0] = -std::sin(phi), frame.m[2][1] = 0, frame.m[2][2] = std::cos(phi);
    Mat3 shape;
    shape.m[0][0] = a, shape.m[0][2] = b, shape.m[1][1] = c;
    return mul(frame, shape);
}

double l1Distance(const Ltc& ltc, const Ggx& ggx, Vec3 wo, double magnitude, unsigned samples) {
    double sum = 0;
    auto term = [&](Vec3 w) {
        double target = ggx.evalCosine(w, wo) / magnitude;
        double model = ltc.eval(w);
        double mix = 0.5 * (ggx.pdf(w, wo) + model);
        return mix > 0 ? std::abs(model - target) / mix : 0.0;
    };
    for (unsigned i = 0; i < samples; ++i) {
        double u1, u2;
        hammersley(i, samples, u1, u2);
        sum += term(ggx.sample(wo, u1, u2));
        sum += term(ltc.sample(u1, u2));
    }
    return sum / (2.0 * samples);
}

LtcTable fitTable(const FitOptions& options) {
    LtcTable table;
    table.options = options;
    table.cells.resize(size_t(options.size) * options.size);
    for (int r = options.size - 1; r >= 0; --r) {
        double roughness = gridRoughness(options, r);
        Ggx ggx{roughness * roughness};
        Params guess{std::log(ggx.alpha), std::log(ggx.alpha), 0.0, 0.0};
        for (int c = 0; c < options.size; ++c) {
            LtcCell& cell = table.cells[size_t(r) * options.size + c];
            cell.roughness = roughness;
            cell.cosTheta = gridCosine(options, c);
            Vec3 wo{std::sqrt(1.0 - cell.cosTheta * cell.cosTheta), 0, cell.cosTheta};
            Vec3 mean;
            lobeMoments(ggx, wo, options.magnitudeSamples, cell.magnitude, cell.fresnel, mean);
            // Two starts, the better kept: the neighbour's fit (smooth tables) and an isotropic lobe about the
            // mean direction (the neighbour's can sit in a poor basin near grazing). The frame's angle is the
            // fourth parameter: the mean direction is only where it starts.
            double meanPhi = std::atan2(mean.x, mean.z);
            auto objective = [&](const Params& p) {
                return fitError(Ltc::fromMatrix(ltcMatrix(std::exp(p[0]), std::exp(p[1]), p[2], p[3])), ggx, wo,
                                cell.magnitude, options.fitSamples);
            };
            Params fromNeighbour = guess;
            if (c == 0) fromNeighbour[3] = meanPhi;
            Params best = nelderMead(objective, fromNeighbour, 0.1, 600);
            Params fresh = nelderMead(objective, {std::log(ggx.alpha), std::log(ggx.alpha), 0.0, meanPhi}, 0.1, 600);
            if (objective(fresh) < objective(best)) best = fresh;
            guess = best;
            cell.m = ltcMatrix(std::exp(best[0]), std::exp(best[1]), best[2], best[3]);
            Ltc ltc = Ltc::fromMatrix(cell.m);
            double scale = ltc.inv.m[1][1];
            cell.inv[0] = ltc.inv.m[0][0] / scale;
            cell.inv[1] = ltc.inv.m[0][2] / scale;
            cell.inv[2] = ltc.inv.m[2][0] / scale;
            cell.inv[3] = ltc.inv.m[2][2] / scale;
            cell.l1Error = l1Distance(ltc, ggx, wo, cell.magnitude, options.errorSamples);
        }
    }
    return table;
}

}  // namespace facet::ltc
