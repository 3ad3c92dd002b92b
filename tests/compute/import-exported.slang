// `__exported import`: importing reexport makes arith's declarations visible too.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
import reexport;

RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    AddN add = { 2 };
    outputBuffer[0] = square(7);
    outputBuffer[1] = cube(3);
    outputBuffer[2] = applyTwice(add, square(3));
}
