// Interface-typed values whose concrete type is known where they are made (Slang's user guide, "Interface-typed
// Values"): a local, a parameter, a return value and a struct field of interface type, and a [mutating]
// requirement called through an interface-typed local (its change is kept).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IHelper {
    int run(int x);
    [mutating] void bump(int by);
};

struct AddHelper : IHelper {
    int offset;
    int run(int x) { return x + offset; }
    [mutating] void bump(int by) { offset += by; }
};

struct ScaleHelper : IHelper {
    float scale;
    int2 pad;
    int run(int x) { return int(float(x) * scale) + pad.x - pad.y; }
    [mutating] void bump(int by) { scale += float(by); }
};

int apply(IHelper h, int x) { return h.run(x) * 10; }

IHelper makeScale(float s) {
    ScaleHelper h;
    h.scale = s;
    h.pad = int2(7, 3);
    return h;
}

struct Holder {
    IHelper helper;
    int base;
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    AddHelper a;
    a.offset = 5;
    IHelper h = a;
    outputBuffer[0] = h.run(2);
    outputBuffer[1] = apply(a, 3);
    IHelper s = makeScale(2.5);
    outputBuffer[2] = s.run(4);
    Holder holder;
    holder.helper = makeScale(0.5);
    holder.base = 100;
    outputBuffer[3] = holder.base + holder.helper.run(8);
    h.bump(10);
    outputBuffer[4] = h.run(1);
    outputBuffer[5] = a.run(1);
    s.bump(1);
    outputBuffer[6] = apply(s, 2);
}
