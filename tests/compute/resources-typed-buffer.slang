// Typed buffers (texel buffers: GLSL samplerBuffer / imageBuffer): Buffer<T> read with operator[] and Load,
// RWBuffer<T> read, written and updated in place, GetDimensions on both, for float, uint, int and float4
// elements bound from ubuffer data.
//TEST_INPUT:ubuffer(data=[1.5 2.5 -4.0 8.0], stride=4):name=floats
//TEST_INPUT:ubuffer(data=[7 11 13 17 19 23], stride=4):name=uints
//TEST_INPUT:ubuffer(data=[-3 5 -9 2], stride=4):name=ints
//TEST_INPUT:ubuffer(data=[1.0 2.0 3.0 4.0 5.0 6.0 7.0 8.0], stride=16):name=vectors
//TEST_INPUT:ubuffer(data=[100 200 300 400], stride=4):name=counters
//TEST_INPUT:ubuffer(data=[0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0], stride=16):name=colors
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
Buffer<float> floats;
Buffer<uint> uints;
Buffer<int> ints;
Buffer<float4> vectors;
RWBuffer<uint> counters;
RWBuffer<float4> colors;
RWStructuredBuffer<int> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    counters[i] = counters[i] + uints[i] * 2;   // each thread its own texel
    colors[i % 2] = float4(0.0, 0.0, 0.0, 0.0);
    DeviceMemoryBarrierWithGroupSync();  // the texels written above are visible to thread 0
    if (i != 0) return;
    outputBuffer[0] = int(floats[1] * 10.0);                // 25
    outputBuffer[1] = int(floats.Load(2) * 10.0);           // -40
    outputBuffer[2] = int(uints[5]) + int(uints.Load(0));   // 30
    outputBuffer[3] = ints[2] * ints.Load(1);               // -45
    float4 v = vectors[1];
    outputBuffer[4] = int(v.x * 1000.0 + v.y * 100.0 + v.z * 10.0 + v.w);  // 5678
    outputBuffer[5] = int(counters[3]);                     // 400 + 17 * 2
    counters[0] += 5;
    outputBuffer[6] = int(counters.Load(0));                // 100 + 14 + 5
    colors[1] = vectors.Load(0) * 2.0;
    outputBuffer[7] = int(colors[1].w * 10.0 + colors[1].x);  // 82
    uint n;
    floats.GetDimensions(n);
    outputBuffer[8] = int(n);                               // 4
    uints.GetDimensions(n);
    outputBuffer[9] = int(n);                               // 6
    vectors.GetDimensions(n);
    outputBuffer[10] = int(n);                              // 2
    colors.GetDimensions(n);
    outputBuffer[11] = int(n) * 10 + int(colors[0].y);      // 20
}
