// The shading situations of the numeric tests (QuadReference.h).
#include <cmath>

#include "QuadReference.h"

namespace facet::test {

namespace {

Vec3 unit(double x, double y, double z) { return ltc::normalize(Vec3{x, y, z}); }

/// A view direction at `degrees` from the normal +y, leaning towards -x (so the mirror direction leans +x).
Vec3 viewAt(double degrees) {
    double a = degrees * ltc::kPi / 180.0;
    return {-std::sin(a), std::cos(a), 0};
}

QuadCase make(std::string name, std::array<Vec3, 4> corners, QuadBxdf bxdf, double roughness, double metallic,
              Vec3 wo, Vec3 normal = {0, 1, 0}, Vec3 position = {0, 0, 0}) {
    QuadCase c;
    c.name = std::move(name);
    c.corners = corners;
    c.position = position;
    c.normal = normal;
    c.wo = wo;
    c.bxdf = bxdf;
    c.roughness = roughness;
    c.metallic = metallic;
    c.radiance = 2.5;
    return c;
}

}  // namespace

std::vector<QuadCase> quadTestCases() {
    using B = QuadBxdf;
    // Squares centred straight above the origin (normal +y), facing down: cross(u, v) = -y.
    auto above = [](double half, double height) {
        return parallelogram({-half, height, -half}, {2 * half, 0, 0}, {0, 0, 2 * half});
    };
    // A vertical quad in the plane x = 1 facing -x, half of it below the horizon.
    auto crossing = parallelogram({1, -1, -1}, {0, 0, 2}, {0, 2, 0});
    // A tilted quad up and to the side of the point, facing it.
    auto oblique = parallelogram({0.5, 1.0, -0.7}, {1.2, 0.9, 0}, {0, 0, 1.4});
    // Where a mirror at 45 degrees sends the view: a quad around the direction (1, 1, 0).
    auto mirror45 = parallelogram({1.6, 1.2, -0.4}, {0, 0, 0.8}, {-0.4, 0.4, 0});
    auto mirror60 = parallelogram({2.2, 0.9, -0.5}, {0, 0, 1.0}, {-0.3, 0.6, 0});
    Vec3 up{0, 1, 0};
    Vec3 tilted = unit(0.5, 1, 0.2);
    return {
        make("lambert_square_above", above(1.0, 2.0), B::Lambertian, 0, 0, up),
        make("lambert_square_above_wide", above(5.0, 0.5), B::Lambertian, 0, 0, up),
        make("lambert_oblique", oblique, B::Lambertian, 0, 0, up),
        make("lambert_horizon_crossing", crossing, B::Lambertian, 0, 0, up),
        make("lambert_tilted_normal_crossing", crossing, B::Lambertian, 0, 0, up, tilted),
        make("lambert_behind_light", above(1.0, -2.0), B::Lambertian, 0, 0, up),
        make("ggx_r050_view45", mirror45, B::Ggx, 0.5, 1.0, viewAt(45)),
        make("ggx_r030_view45_f0half", mirror45, B::Ggx, 0.3, 0.5, viewAt(45)),
        make("ggx_r025_view60", mirror60, B::Ggx, 0.25, 1.0, viewAt(60)),
        make("ggx_r080_view0", above(1.0, 2.0), B::Ggx, 0.8, 1.0, up),
        make("ggx_r015_view20_oblique", oblique, B::Ggx, 0.15, 1.0, viewAt(20)),
        make("ggx_r060_view30_crossing", crossing, B::Ggx, 0.6, 1.0, viewAt(30)),
        make("ggx_r040_view75", mirror60, B::Ggx, 0.4, 1.0, viewAt(75)),
        make("metal_rough_dielectric_r050", mirror45, B::MetallicRoughness, 0.5, 0.0, viewAt(45)),
        make("metal_rough_metal_r030", oblique, B::MetallicRoughness, 0.3, 1.0, viewAt(30)),
        make("metal_rough_half_r070_crossing", crossing, B::MetallicRoughness, 0.7, 0.5, viewAt(40)),
    };
}

}  // namespace facet::test
