// Overload resolution by parameter type (int, uint, float, vector, struct) and by arity.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Tag { int v; };

int pick(int x) { return 1; }
int pick(uint x) { return 2; }
int pick(float x) { return 3; }
int pick(float3 x) { return 4; }
int pick(Tag t) { return 5 + t.v; }
int pick(int x, int y) { return 6; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Tag t = { 10 };
    outputBuffer[0] = pick(1);
    outputBuffer[1] = pick(1u);
    outputBuffer[2] = pick(1.0);
    outputBuffer[3] = pick(float3(1, 2, 3));
    outputBuffer[4] = pick(t);
    outputBuffer[5] = pick(1, 2);
}
