// Overload resolution by specificity, as Slang ranks equally cheap candidates: a non-generic overload beats a
// generic one, and a generic with fewer generic parameters beats one with more (`arr<let N>(int[N])` over
// `arr<T, let N>(T[N])`, `pair<T>(T, T)` over `pair<T, U>(T, U)`); conversion cost still comes first.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct A { int x; };
struct B { int y; };

int kind<T>(T x) { return 1; }
int kind(A a) { return 3; }

int arr<T, let N : int>(T x[N]) { return 100; }
int arr<let N : int>(int x[N]) { return 200; }

int pair<T, U>(T a, U b) { return 10; }
int pair<T>(T a, T b) { return 20; }

int size<let N : int>(vector<float, N> v) { return N; }
int size(float3 v) { return 30; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    A a;
    B b;
    outputBuffer[0] = kind(a) * 10 + kind(b);
    int ia[2];
    float fa[2];
    outputBuffer[1] = arr(ia) + arr(fa);
    outputBuffer[2] = pair(1, 2) * 100 + pair(1, 2.5);
    outputBuffer[3] = size(float3(0, 0, 0)) * 10 + size(float2(0, 0));
    outputBuffer[4] = pair(a, a) + pair(a, b);
}
