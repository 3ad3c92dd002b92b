// Conversions: an enum from an integer with `E(x)` and `(E)x`, back with `int(e)` / `uint(e)`, implicitly to
// int in arithmetic, and round trips through variables and parameters.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

enum class Op : int { Add = 1, Sub = 2, Mul = 4 };

int apply(Op op, int a, int b) {
    if (op == Op::Add) return a + b;
    if (op == Op::Sub) return a - b;
    return a * b;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Op o = Op(2);
    outputBuffer[0] = apply(o, 10, 3);
    outputBuffer[1] = apply(Op(4), 6, 7);
    outputBuffer[2] = apply((Op)1, 6, 7);
    int raw = 4;
    Op fromVar = Op(raw);
    outputBuffer[3] = int(fromVar) + 100;
    uint u = 2u;
    outputBuffer[4] = int(uint(Op(u)));
    outputBuffer[5] = apply(Op(int(Op::Add) + int(Op::Sub) - 1), 9, 9);  // Op(2): Sub
    outputBuffer[6] = int(Op::Mul) * 3;
    Op copy = fromVar;
    outputBuffer[7] = copy == Op::Mul ? 1 : 0;
}
