//FACETC-ARGS: -entry csMain -stage compute
// Statements and declarations: cbuffer members, static consts, enums, constructors, default, out and inout
// arguments, for/while/do-while/switch/continue/break, initializer lists, scalar selects (from the IR golden
// lowering-basics.slang, with an entry point).
enum Mode { Off, Scale = 3, Offset };

cbuffer Frame {
    float4x4 viewProj;
    float time;
};

static const float kScale = 2.5;
static const int kWeights[3] = {1, 2, 3};

struct Ray {
    float3 origin;
    float3 direction;
    __init(float3 o, float3 d) { origin = o; direction = normalize(d); }
    float3 at(float t) { return origin + direction * t; }
};

float weighted(float x, float w = 0.5) { return x * w; }

void split(float3 v, out float len, inout float3 dir) {
    len = length(v);
    dir = v / len;
}

float4 shade(float3 n, int count, Mode mode) {
    Ray r = Ray(float3(0, 0, 0), n);
    float3 p = r.at(time);
    float len;
    float3 dir = 1;
    split(p, len, dir);
    float acc = 0;
    for (int i = 0; i < count; ++i) {
        if (i == 2) continue;
        acc += weighted(i) * kWeights[i % 3];
    }
    int k = 0;
    while (k < 4) { k += 1; if (acc > 10) break; }
    do { acc -= 1; } while (acc > 100);
    switch (mode) {
    case Mode.Off: acc = 0; break;
    case Mode.Scale: acc *= kScale; break;
    default: break;
    }
    float2 uv = {p.x, p.y};
    uint bits = count > 0 ? 1u : 0u;
    return float4(dir.zyx * acc, uv.x + bits);
}

RWStructuredBuffer<float4> results;

[numthreads(2, 1, 1)]
void csMain(uint3 id : SV_DispatchThreadID) {
    results[id.x] = shade(float3(1, 0, 0), int(id.x) + 3, id.x == 0 ? Mode.Scale : Mode.Offset);
}
