// Instances of a generic struct (Box<Leaf>, Box<Box<Leaf>>) stored in interface-typed values: each instance is
// a conformance of its own, boxed with its fields' words.
//TEST_INPUT:ubuffer(data=[0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;
interface IGet { int get(); };
struct Box<T : IGet> : IGet { T inner; int get() { return inner.get() + 1; } };
struct Leaf : IGet { int v; int get() { return v; } };
int use(IGet g) { return g.get(); }
[numthreads(1,1,1)]
void computeMain() {
    Box<Leaf> b; b.inner.v = 4;
    Box<Box<Leaf> > bb; bb.inner = b;
    outputBuffer[0] = use(b);
    outputBuffer[1] = use(bb);
}
