// A generic method of a non-generic struct, its type argument inferred from a parameter.
//TEST_INPUT:ubuffer(data=[0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IScore { int score(); };
struct Low : IScore { int score() { return 1; } };
struct High : IScore { int score() { return 9; } };

struct Judge {
    int weight;
    int rate<S : IScore>(S s) { return s.score() * weight; }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Judge j = { 5 };
    Low l;
    High h;
    outputBuffer[0] = j.rate(l);
    outputBuffer[1] = j.rate(h) + j.rate<Low>(l);
}
