// reflect (exact on axis-aligned normals) and refract (rounded), including total internal reflection.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

int milli(float x) { return int(round(x * 1000)); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float3 r = reflect(float3(1, -1, 0), float3(0, 1, 0));
    outputBuffer[0] = int(r.x);
    outputBuffer[1] = int(r.y);
    float3 straight = refract(float3(0, -1, 0), float3(0, 1, 0), 0.5);
    outputBuffer[2] = milli(straight.y);
    float3 bent = refract(normalize(float3(1, -1, 0)), float3(0, 1, 0), 1.0 / 1.5);
    outputBuffer[3] = milli(bent.x);
    outputBuffer[4] = milli(bent.y);
    float3 total = refract(normalize(float3(1, -0.2, 0)), float3(0, 1, 0), 1.5);
    outputBuffer[5] = milli(total.x);
    outputBuffer[6] = milli(length(total));
}
