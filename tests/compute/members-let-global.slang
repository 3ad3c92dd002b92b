// `let` at module and namespace scope is a constant (never a shader parameter), usable in array sizes;
// a local `let` of a constant is one too.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

let kCount = 4;
let kScale : float = 2.5;
namespace limits { let kMax = 9; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int values[kCount];
    for (int i = 0; i < kCount; i++) values[i] = i * i;
    let n = 3;
    float weights[n];
    for (int j = 0; j < n; j++) weights[j] = kScale * j;
    outputBuffer[0] = values[kCount - 1];
    outputBuffer[1] = int(weights[2] * 2.0);
    outputBuffer[2] = limits.kMax + kCount;
    outputBuffer[3] = n * kCount;
}
