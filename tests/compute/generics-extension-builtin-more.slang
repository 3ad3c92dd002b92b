// Extensions of builtin types, further: a static method (`float.two()`), a [mutating] method changing `this`
// on an int, and a vector extension called from a generic whose vector size is itself a parameter; a default
// body reached through a where-clause bound.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;
extension float { static float two() { return 2.0; } };
extension int { [mutating] void inc() { this += 1; } };
interface IFoo { int foo(); int bar() { return foo() + 100; } };
struct A : IFoo { int foo() { return 1; } };
int g<T>(T t) where T : IFoo { return t.bar(); }
extension<let N : int> vector<int, N> { int sum() { int s = 0; for (int i = 0; i < N; ++i) s += this[i]; return s; } };
int h<let N : int>(vector<int, N> v) { return v.sum(); }
[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = int(float.two() * 10);
    int x = 5; x.inc(); x.inc();
    outputBuffer[1] = x;
    A a;
    outputBuffer[2] = g(a);
    outputBuffer[3] = h(int3(1, 2, 3)) + int2(5, 6).sum();
}
