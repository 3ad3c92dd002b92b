// Enums used as bit flags: combined and tested through their underlying integers, stored in a uint, and
// compared after conversions back with E(x).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

enum class Feature : uint { None = 0, Shadows = 1, Fog = 2, Bloom = 4, All = 7 };

bool has(uint mask, Feature f) { return (mask & uint(f)) != 0; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint mask = uint(Feature::Shadows) | uint(Feature::Bloom);
    outputBuffer[0] = mask;
    outputBuffer[1] = (has(mask, Feature::Fog) ? 10u : 0u) + (has(mask, Feature::Bloom) ? 1u : 0u);
    Feature all = Feature(mask | uint(Feature::Fog));
    outputBuffer[2] = all == Feature::All ? 1u : 0u;
    uint count = 0;
    for (uint bit = 1; bit <= 4; bit <<= 1)
        if (has(uint(Feature::All) & ~uint(Feature::Fog), Feature(bit))) count++;
    outputBuffer[3] = count;
    outputBuffer[4] = uint(Feature::None) + uint(Feature(3)) * 100;
}
