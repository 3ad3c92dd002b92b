// Overload resolution ranks conversions as Slang does: a uint argument picks an int overload over a float one
// (same-size unsigned -> signed is cheaper than integer -> float), bool picks int, int picks uint over float,
// and the same holds elementwise for vectors and summed over several arguments.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

int pick(int x) { return 1; }
int pick(float x) { return 2; }
int sel(uint x) { return 3; }
int sel(float x) { return 4; }
int two(int a, int b) { return 5; }
int two(float a, float b) { return 6; }
int vec(int3 v) { return 7; }
int vec(float3 v) { return 8; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint u = 3;
    int i = -2;
    bool b = true;
    outputBuffer[0] = pick(u);
    outputBuffer[1] = pick(b);
    outputBuffer[2] = pick(2.5);
    outputBuffer[3] = sel(i);
    outputBuffer[4] = two(u, i);
    outputBuffer[5] = vec(dispatchThreadID);
    outputBuffer[6] = pick(u) * 10 + pick(i);
}
