// The intrinsics with out results: sincos, modf and frexp, on scalars and vectors, writing locals, a swizzle
// and a struct field; frexp's exponent has the value's float type (as in Slang).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Pair { float3 s; float3 c; };

int milli(float x) { return int(round(x * 1000.0)); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float s, c;
    sincos(0.5, s, c);
    outputBuffer[0] = milli(s);
    outputBuffer[1] = milli(c);
    Pair p;
    sincos(float3(0.25, 1.0, 2.0), p.s, p.c);
    outputBuffer[2] = milli(p.s.x + p.s.y + p.s.z);
    outputBuffer[3] = milli(p.c.x + p.c.y + p.c.z);

    float whole;
    float frac = modf(2.75, whole);
    outputBuffer[4] = int(frac * 100.0);
    outputBuffer[5] = int(whole);
    float2 wholes = float2(0, 0);
    float2 fracs = modf(float2(-1.5, 3.25), wholes);
    outputBuffer[6] = int(fracs.x * 100.0);
    outputBuffer[7] = int(fracs.y * 100.0);
    outputBuffer[8] = int(wholes.x) * 10 + int(wholes.y);

    float e;
    float m = frexp(8.0, e);
    outputBuffer[9] = int(m * 100.0);
    outputBuffer[10] = int(e);
    float4 es = float4(0, 0, 0, 0);
    float2 ms = frexp(float2(3.0, 0.75), es.zw);
    outputBuffer[11] = int(ms.x * 100.0) * 1000 + int(ms.y * 100.0);
    outputBuffer[12] = int(es.z) * 10 + int(es.w);
    // The argument is evaluated once.
    int calls = 0;
    float t = 0.0;
    sincos(float(++calls), s, c);
    outputBuffer[13] = calls;
    outputBuffer[14] = milli(s * s + c * c);
    outputBuffer[15] = milli(modf(-0.25, t)) - int(t);
}
