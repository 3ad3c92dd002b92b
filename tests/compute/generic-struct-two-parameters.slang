// A generic struct with two type parameters, a generic function swapping them, nested applications.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Pair<A, B> {
    A first;
    B second;
};

Pair<B, A> swap<A, B>(Pair<A, B> p) {
    Pair<B, A> q;
    q.first = p.second;
    q.second = p.first;
    return q;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Pair<int, float> p;
    p.first = 3;
    p.second = 4.5;
    Pair<float, int> q = swap(p);
    Pair<Pair<int, int>, int> nested;
    nested.first.first = 10;
    nested.first.second = 20;
    nested.second = 30;
    outputBuffer[0] = q.second;
    outputBuffer[1] = int(q.first * 2);
    outputBuffer[2] = nested.first.second + nested.second;
    outputBuffer[3] = swap(nested).first;
}
