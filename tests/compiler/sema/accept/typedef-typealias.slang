// typedef and typealias: for builtin types, structs, arrays, generic applications, and a generic
// typealias; used as parameter, field and local types.
typedef float3 Color;
typedef float4x4 Matrix;
typealias Index = uint;
typedef float Kernel[5];

struct Material {
    Color albedo;
    Color emission;
};
typedef Material MaterialData;
typealias Materials = StructuredBuffer<Material>;

struct Pair<T> {
    T first;
    T second;
};
typealias FloatPair = Pair<float>;
typealias PairOf<T> = Pair<T>;

Materials gMaterials;

Color emitted(Index id) {
    MaterialData m = gMaterials[id];
    return m.emission;
}

float range(FloatPair p) { return p.second - p.first; }

Color average(PairOf<Color> p) { return (p.first + p.second) * 0.5; }

float convolve(Kernel k, float center) {
    float s = 0;
    for (int i = 0; i < 5; ++i) s += k[i] * center;
    return s;
}

float4 transform(Matrix m, Color c) { return mul(m, float4(c, 1)); }
