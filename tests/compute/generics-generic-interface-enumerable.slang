// Generic interfaces with associated types bounded by generic interfaces (Slang's IEnumerable<T> with
// `associatedtype Enumerator : IEnumerator<T>`): generic code walks C.Enumerator and its values are T = int.
// Also a generic interface's default body (`T twice() { return get(); }`), and an extension whose
// conformance a generic struct's own method satisfies.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;
interface IEnumerator<T> { This moveNext(); bool isEnd(); T getValue(); };
interface IEnumerable<T> { associatedtype Enumerator : IEnumerator<T>; Enumerator getEnumerator(); };
struct CountEnum : IEnumerator<int> {
    int i; int n;
    CountEnum moveNext() { CountEnum c; c.i = i + 1; c.n = n; return c; }
    bool isEnd() { return i >= n; }
    int getValue() { return i * i; }
};
struct Range : IEnumerable<int> {
    typealias Enumerator = CountEnum;
    int n;
    CountEnum getEnumerator() { CountEnum c; c.i = 0; c.n = n; return c; }
};
int total<C : IEnumerable<int> >(C c) {
    int s = 0;
    C.Enumerator e = c.getEnumerator();
    for (int k = 0; k < 100 && !e.isEnd(); ++k) { s += e.getValue(); e = e.moveNext(); }
    return s;
}
interface IShow { int show(); };
struct Box<T> { int v; int show() { return v + 5; } };
extension<T> Box<T> : IShow {};
int display<S : IShow>(S s) { return s.show(); }
interface IGet<T> { T get(); T twice() { return get(); } };
struct G : IGet<int> { int get() { return 21; } };
int viaG<X : IGet<int> >(X x) { return x.twice(); }
[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Range r; r.n = 4;
    outputBuffer[0] = total(r);
    Box<float> b; b.v = 3;
    outputBuffer[1] = display(b);
    G g;
    outputBuffer[2] = viaG(g) + g.twice();
}
