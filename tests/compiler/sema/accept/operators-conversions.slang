// Operators: arithmetic, comparison (vector results), logical, bitwise and shifts, compound assignment,
// increments, the conditional, comma, casts (C style and constructor style), and HLSL's implicit
// conversions (int to float, splats, truncation by cast, bool to number).
float3 arithmetic(float3 a, float3 b, float s) {
    float3 r = a + b * s - a / (b + 1) % 2.0;
    r += 1;
    r -= a;
    r *= s;
    r /= 2;
    r = -r;
    return +r;
}

bool3 compare(float3 a, float3 b) {
    bool3 lt = a < b;
    bool3 eq = a == b;
    bool3 ge = a >= b;
    return bool3(lt.x || eq.x, lt.y || eq.y, ge.z && !lt.z);
}

uint bits(uint x, int shift) {
    uint y = (x << shift) | (x >> (32 - shift));
    y ^= 0xA5A5A5A5u;
    y &= ~0xFu;
    y |= 1u;
    y <<= 1;
    y >>= 2;
    return y % 7u;
}

int counters(int n) {
    int i = 0;
    int pre = ++i;
    int post = i++;
    --i;
    i--;
    int a = 0, b = 0;
    for (int k = 0, j = n; k < j; ++k, --j) a += k;
    b = (a, n);
    return pre + post + i + a + b;
}

float conversions(int i, uint u, bool flag, float4 v, half h) {
    float f = i;                  // int -> float
    float g = u + 0.5;            // uint -> float
    float3 t = (float3)v;         // explicit truncation
    float2 w = float2(v.xy);
    int k = (int)f + int(g);      // casts both ways
    float fromBool = flag;        // bool -> float
    double d = f;                 // widening
    float back = float(d) + h;    // half -> float
    bool nonZero = k != 0 && !flag || (u > 3u);
    return f + g + t.x + w.y + k + fromBool + back + (nonZero ? 1 : 0);
}
