// An associated type satisfied by a nested struct, and an associated type used as a generic struct's field type.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IState { int read(); };
interface IMachine {
    associatedtype State : IState;
    State start();
    State step(State s);
};

struct Counter : IMachine {
    struct State : IState {
        int n;
        int read() { return n; }
    };
    State start() { State s; s.n = 1; return s; }
    State step(State s) { State t; t.n = s.n * 3; return t; }
};

struct Runner<M : IMachine> {
    M machine;
    M.State current;
    [mutating] void run(int steps) {
        current = machine.start();
        for (int i = 0; i < steps; ++i) current = machine.step(current);
    }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Runner<Counter> r;
    r.run(4);
    outputBuffer[0] = r.current.read();
    Counter c;
    Counter.State s = c.step(c.step(c.start()));
    outputBuffer[1] = s.n;
    r.run(0);
    outputBuffer[2] = r.current.n;
}
