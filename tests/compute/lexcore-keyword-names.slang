// Contextual keywords as names: `in`, `out` and `inout` are modifiers only before another word (the type),
// and otherwise name parameters, locals and fields, as Slang allows.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Port {
    int in;
    int out;
};

int blend(int in, int out) { return in * 10 + out; }

// A modifier before the type and a keyword-named parameter in one list.
void route(in int inout, out int out) { out = inout * 3; }

int sum(Port p) { return p.in + p.out; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int inout = 4;
    int in = 7;
    int out;
    route(in, out);                  // out = 21
    outputBuffer[0] = blend(inout, in);  // 47
    outputBuffer[1] = out;
    Port port;
    port.in = 5;
    port.out = -2;
    outputBuffer[2] = sum(port);
    in = in * 2;                     // a statement that starts with the name
    outputBuffer[3] = in;
    inout += 1;
    outputBuffer[4] = inout;
    outputBuffer[5] = port.in * port.out;
}
