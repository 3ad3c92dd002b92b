// The primary file of module `heightfield`, split over two files: heightfield-normals.slang is
// `__include`d and shares this file's declarations (and it sees them: it calls height()).
module heightfield;

__exported import noise;  // importers of heightfield see the noise functions too

__include "heightfield-normals.slang";

struct Heightfield {
    float scale;
    float frequency;
    int octaves;
};

float height(Heightfield h, float2 p) {
    float sum = 0;
    float amplitude = 1;
    float2 q = p * h.frequency;
    for (int i = 0; i < h.octaves; ++i) {
        sum += valueNoise(q) * amplitude;
        q *= 2;
        amplitude *= 0.5;
    }
    return sum * h.scale;
}
