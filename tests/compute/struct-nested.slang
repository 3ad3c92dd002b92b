// Structs inside structs: chained member access, writes to an inner field, inner struct copied out.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float> outputBuffer;

struct Range {
    float lo;
    float hi;
};

struct Box {
    Range x;
    Range y;
    float weight;
};

float area(Box b) { return (b.x.hi - b.x.lo) * (b.y.hi - b.y.lo); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Box b;
    b.x.lo = 1; b.x.hi = 4;
    b.y.lo = -1; b.y.hi = 1.5;
    b.weight = 0.25;
    Range r = b.y;
    r.hi = 100;
    outputBuffer[0] = area(b);
    outputBuffer[1] = b.y.hi;
    outputBuffer[2] = r.hi + r.lo;
    outputBuffer[3] = area(b) * b.weight;
}
