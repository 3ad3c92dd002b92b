// Namespaces: functions and constants reached with `::` and with `.`, from outside and inside the namespace.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

namespace Math {
    static const int kScale = 7;
    int twice(int x) { return 2 * x; }
    int scaled(int x) { return twice(x) * kScale; }  // unqualified inside its own namespace
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = Math::twice(5);
    outputBuffer[1] = Math.twice(-3);
    outputBuffer[2] = Math::kScale;
    outputBuffer[3] = Math.kScale + 1;
    outputBuffer[4] = Math::scaled(3);
    outputBuffer[5] = Math.scaled(Math::twice(1));
}
