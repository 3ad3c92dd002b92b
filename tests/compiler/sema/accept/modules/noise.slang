// A module of hash and noise functions (imported by modules/terrain.slang through the search path).
module noise;

uint hash(uint x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    return x ^ (x >> 16);
}

float random(uint2 p) { return float(hash(p.x ^ hash(p.y))) / 4294967296.0; }

float valueNoise(float2 p) {
    uint2 i = uint2(floor(p));
    float2 f = frac(p);
    float2 u = f * f * (3 - 2 * f);
    float a = random(i), b = random(i + uint2(1, 0)), c = random(i + uint2(0, 1)), d = random(i + uint2(1, 1));
    return lerp(lerp(a, b, u.x), lerp(c, d, u.x), u.y);
}
