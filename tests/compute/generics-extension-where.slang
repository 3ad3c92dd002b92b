// Extensions with where clauses: `extension<T> Box<T> : IShow where T : IShow` makes Box<T> conform only when
// T does; the extension's methods use T's requirements.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IShow { int show(); };
struct Digit : IShow {
    int d;
    int show() { return d; }
};
struct Box<T> { T inner; };

extension<T> Box<T> : IShow where T : IShow {
    int show() { return inner.show() * 10 + 1; }
};

int display<S : IShow>(S s) { return s.show(); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Box<Digit> b;
    b.inner.d = 4;
    Box<Box<Digit> > bb;
    bb.inner = b;
    outputBuffer[0] = display(b);
    outputBuffer[1] = display(bb);
    outputBuffer[2] = b.show();
}
