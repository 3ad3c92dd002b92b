// Which method a call reaches when extensions declare one of the same name, as Slang ranks them: the type's
// own member over an extension's, a non-generic extension's over a blanket (generic) extension's, a direct
// conformance's witness over a blanket extension's; an extension's overload with other parameters joins in.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IBase {};
interface IFoo { int foo(); };

struct Direct : IBase, IFoo {
    int foo() { return 0; }
    int name() { return 1; }
};
struct Indirect : IBase {};

extension<T : IBase> T : IFoo {
    int foo() { return 1; }
};
extension<T : IBase> T {
    int tag() { return 10; }
};
extension Indirect {
    int tag() { return 20; }
};
extension Direct {
    int name() { return 2; }
    int name(int x) { return 30 + x; }
};

int helper<T : IFoo>(T t) { return t.foo(); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Direct d;
    Indirect i;
    outputBuffer[0] = helper(d) * 10 + helper(i);
    outputBuffer[1] = d.foo() * 10 + i.foo();
    outputBuffer[2] = d.name() * 100 + d.name(3);
    outputBuffer[3] = d.tag() * 100 + i.tag();
    outputBuffer[4] = helper(i) + i.foo();
}
