// Generic T : IArithmetic through inout and out parameters, with explicit generic arguments.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

void scale<T : IArithmetic>(inout T x, T k) { x *= k; }
void split<T : IArithmetic>(T x, out T lower, out T rest) { lower = x / T(2); rest = x - lower; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int a = 6;
    scale(a, 7);
    outputBuffer[0] = a;
    float b = 1.5;
    scale<float>(b, 4.0);
    outputBuffer[1] = int(b);
    int h, r;
    split(11, h, r);
    outputBuffer[2] = h;
    outputBuffer[3] = r;
    float2 fh, fr;
    split(float2(3, 10), fh, fr);
    outputBuffer[4] = int(fh.x * 10);
    outputBuffer[5] = int(fr.y);
    uint3 c = uint3(1, 2, 3);
    scale(c, uint3(5, 5, 5));
    outputBuffer[6] = int(c.z);
    split<int>(-7, h, r);
    outputBuffer[7] = h * 10 + r;
}
