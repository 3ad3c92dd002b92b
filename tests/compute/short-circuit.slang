// && and || evaluate their right operand only when needed: the calls that must not run leave no trace.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

bool bump(inout int counter, bool result) {
    counter += 1;
    return result;
}

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int i = int(dispatchThreadID.x);
    int calls = 0;
    if ((i & 1) != 0 && bump(calls, true)) calls += 10;
    if ((i & 2) != 0 || bump(calls, false)) calls += 100;
    outputBuffer[i] = calls;
}
