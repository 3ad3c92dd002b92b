// Extensions of builtin scalar types: `extension int : IDouble` and `extension float : IDouble` make them
// usable where the interface is bound, and their methods callable on values.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IDouble { int doubled(); };

extension int : IDouble {
    int doubled() { return this * 2; }
};
extension float : IDouble {
    int doubled() { return int(this * 2.0); }
};
extension uint {
    uint plusOne() { return this + 1u; }
};

int useDouble<T : IDouble>(T t) { return t.doubled() + 1; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int i = 21;
    float f = 1.5;
    outputBuffer[0] = i.doubled();
    outputBuffer[1] = useDouble(i);
    outputBuffer[2] = useDouble(f);
    uint u = 9u;
    outputBuffer[3] = int(u.plusOne());
}
