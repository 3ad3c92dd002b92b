// Every statement: blocks and local scopes (shadowing), if/else chains, for (with declarations, empty
// parts), while, do-while, switch with fall-through labels and default, break, continue, return, discard,
// and expression statements; loop attributes.
Texture2D gMask;
SamplerState gPoint;

float4 alphaTested(float2 uv, float4 color) {
    if (gMask.Sample(gPoint, uv).r < 0.5) discard;
    return color;
}

int findFirst(uint bits) {
    for (int i = 0; i < 32; ++i) {
        if ((bits & (1u << i)) == 0) continue;
        return i;
    }
    return -1;
}

float marchHeight(Texture2D height, SamplerState s, float2 uv, float2 dir) {
    float t = 0;
    int steps = 0;
    [loop]
    while (t < 1.0) {
        float h = height.SampleLevel(s, uv + dir * t, 0).r;
        if (h > t) break;
        t += 0.05;
        steps++;
    }
    do {
        t -= 0.01;
    } while (t > 0.5 && steps-- > 0);
    return t;
}

float3 debugColor(int mode, float3 n, float depth) {
    float3 c;
    switch (mode) {
        case 0:
        case 1:
            c = n * 0.5 + 0.5;
            break;
        case 2: {
            float d = frac(depth * 10);
            c = float3(d, d, d);
            break;
        }
        default:
            c = float3(1, 0, 1);
            break;
    }
    return c;
}

float scopes(float x) {
    float y = x;
    {
        float y = x * 2;  // shadows the outer y
        x = y;
    }
    for (;;) {
        if (x > 100) break;
        x *= 2;
    }
    int i;
    for (i = 0; i < 3; i++) y += i;
    if (y > 10) y = 10;
    else if (y < 0) y = 0;
    else y = y * 0.5;
    ;
    return x + y;
}
