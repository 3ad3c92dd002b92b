// `is` on interface-typed values, [anyValueSize(N)], arrays of interface-typed values, an `out` parameter of
// interface type, and a [mutating] requirement dispatched at run time (Slang's user guide, "Interface-typed
// Values" and "`is` and `as` Operator"). The conformances hold bool, enum, vector and matrix data.
//TEST_INPUT:ubuffer(data=[2 0 3 1], stride=4):name=picks
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> picks;
RWStructuredBuffer<int> outputBuffer;

enum Mode { Low = 3, High = 9 };

[anyValueSize(32)]
interface ICounter {
    int value();
    [mutating] void step();
};

struct Flag : ICounter {
    bool on;
    int value() { return on ? 1 : 0; }
    [mutating] void step() { on = !on; }
};

struct Moded : ICounter {
    Mode mode;
    int n;
    int value() { return int(mode) * 100 + n; }
    [mutating] void step() { n += 1; mode = mode == Mode.Low ? Mode.High : Mode.Low; }
};

struct Grid : ICounter {
    float2x2 m;
    int value() { return int(m[0][0] + m[0][1] * 10.0 + m[1][0] * 100.0 + m[1][1] * 1000.0); }
    [mutating] void step() { m[1] = m[1] + float2(1.0, 2.0); }
};

struct Offset : ICounter {
    int3 v;
    int value() { return v.x - v.y + v.z; }
    [mutating] void step() { v.z = v.z * 2; }
};

void pick(int k, out ICounter c) {
    if (k == 0) {
        Flag f;
        f.on = true;
        c = f;
    } else if (k == 1) {
        Moded m;
        m.mode = Mode.Low;
        m.n = 5;
        c = m;
    } else if (k == 2) {
        Grid g;
        g.m = float2x2(1.0, 2.0, 3.0, 4.0);
        c = g;
    } else {
        Offset o;
        o.v = int3(10, 4, 7);
        c = o;
    }
}

int kindOf(ICounter c) {
    if (c is Flag) return 1;
    if (c is Moded) return 2;
    if (c is Grid) return 3;
    return c is Offset ? 4 : 0;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    ICounter counters[4];
    for (int i = 0; i < 4; ++i) pick(picks[i], counters[i]);
    for (int i = 0; i < 4; ++i) {
        outputBuffer[i] = kindOf(counters[i]) * 100000 + counters[i].value();
        counters[i].step();
        outputBuffer[4 + i] = counters[i].value();
    }
    ICounter c = counters[3];
    c.step();
    outputBuffer[8] = c.value();
    outputBuffer[9] = counters[3].value();
    outputBuffer[10] = (counters[0] is Grid) ? 1 : 0;
    outputBuffer[11] = (counters[1] is Grid) ? 1 : 0;
}
