// Generic typealiases: of a generic struct, of a vector with a value parameter, of an array, with a default,
// and an alias used as a bound-checked generic argument.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface ISized { int size(); };
struct Pair<T> : ISized {
    T a, b;
    int size() { return 2; }
};

typealias PairOf<T> = Pair<T>;
typealias Vec<let N : int> = vector<float, N>;
typealias Ints<let N : int> = int[N];
typealias IntPair = PairOf<int>;

int sizeOf<S : ISized>(S s) { return s.size(); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    PairOf<float> p;
    p.a = 1.5;
    p.b = 2.5;
    outputBuffer[0] = int(p.a + p.b) + sizeOf(p) * 10;
    Vec<3> v = Vec<3>(1, 2, 3);
    outputBuffer[1] = int(v.x + v.y + v.z);
    Ints<4> arr = { 1, 2, 3, 4 };
    outputBuffer[2] = arr[0] + arr[3];
    IntPair q;
    q.a = 7;
    q.b = 8;
    outputBuffer[3] = q.a * 10 + q.b;
}
