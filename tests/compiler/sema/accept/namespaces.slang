// Namespaces: nested, reopened, qualified with `::` and `.`, a `using` of a namespace, and a type and a
// function of the same name in two namespaces.
namespace color {
    static const float3 kLumaWeights = float3(0.2126, 0.7152, 0.0722);

    float luminance(float3 rgb) { return dot(rgb, kLumaWeights); }

    namespace srgb {
        float3 toLinear(float3 c) { return pow(c, 2.2); }
        float3 fromLinear(float3 c) { return pow(c, 1.0 / 2.2); }
    }
}

// Reopened: adds to the same namespace.
namespace color {
    struct Hsv {
        float h, s, v;
    };

    float3 saturateColor(float3 rgb, float amount) {
        float l = luminance(rgb);
        return lerp(float3(l, l, l), rgb, amount);
    }
}

namespace geometry {
    struct Hsv {  // the same name as color::Hsv, no clash
        float heading;
    };
    float luminance(float3 n) { return n.z; }
}

namespace post.grading {
    float3 apply(float3 c) { return color::saturateColor(c, 1.1); }
}

using namespace color;

float3 grade(float3 srgbIn) {
    float3 lin = color::srgb::toLinear(srgbIn);
    lin = post.grading.apply(lin);
    color::Hsv hsv;
    hsv.v = luminance(lin);
    geometry::Hsv g;
    g.heading = geometry::luminance(float3(0, 0, 1));
    return color.srgb.fromLinear(lin) * hsv.v + g.heading;
}
