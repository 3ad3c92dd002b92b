// Associated types: an interface requiring a type (with a bound), satisfied by a typedef, a typealias and a
// nested struct; generic code using `T.Assoc` values and calling their requirements.
interface ISample {
    float3 value();
};

interface IGenerator {
    associatedtype Sample : ISample;
    Sample generate(uint index);
};

struct ColorSample : ISample {
    float3 rgb;
    float3 value() { return rgb; }
};

// Satisfied by a typedef.
struct Palette : IGenerator {
    float3 colors[4];
    typedef ColorSample Sample;
    ColorSample generate(uint index) {
        ColorSample s;
        s.rgb = colors[index % 4];
        return s;
    }
};

// Satisfied by a typealias.
struct Gradient : IGenerator {
    float3 from, to;
    typealias Sample = ColorSample;
    ColorSample generate(uint index) {
        ColorSample s;
        s.rgb = lerp(from, to, frac(index * 0.1));
        return s;
    }
};

// Satisfied by a nested struct.
struct Noise : IGenerator {
    uint seed;
    struct Sample : ISample {
        float v;
        float3 value() { return float3(v, v, v); }
    };
    Sample generate(uint index) {
        Sample s;
        uint h = (index ^ seed) * 2654435761u;
        s.v = float(h >> 8) / 16777216.0;
        return s;
    }
};

float3 accumulate<G : IGenerator>(G gen, uint count) {
    float3 sum = 0;
    for (uint i = 0; i < count; ++i) {
        G.Sample s = gen.generate(i);
        sum += s.value();
    }
    return sum / max(count, 1u);
}

float3 use(Palette p, Gradient g, Noise n) {
    Noise.Sample direct = n.generate(3);
    return accumulate(p, 4) + accumulate(g, 10) + accumulate(n, 16) + direct.v;
}
