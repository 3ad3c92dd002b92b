// The core interfaces' requirement methods called on builtin scalars (Slang's core module: IArithmetic's
// add/sub/mul/div/mod/neg, IComparable's lessThan/lessThanOrEquals/equals, ILogical's shl/shr/bitAnd/
// bitOr/bitXor/bitNot and the logical and/or/not, IInteger's toInt/toUInt, IFloat's toFloat/scale).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int a = 17;
    int b = -5;
    outputBuffer[0] = a.add(b);
    outputBuffer[1] = a.sub(b);
    outputBuffer[2] = a.mul(b);
    outputBuffer[3] = a.div(b);
    outputBuffer[4] = a.mod(b);
    outputBuffer[5] = b.neg();
    outputBuffer[6] = (a.lessThan(b) ? 1 : 0) | (b.lessThan(a) ? 2 : 0) | (a.lessThanOrEquals(17) ? 4 : 0) |
                      (a.equals(17) ? 8 : 0) | (a.equals(b) ? 16 : 0);
    uint u = 0xF0u;
    outputBuffer[7] = int(u.shl(4).bitOr(3u));
    outputBuffer[8] = int(u.shr(2).bitAnd(0x1Cu).bitXor(1u));
    outputBuffer[9] = a.bitNot();
    int z = 0;
    outputBuffer[10] = a.and(0) + a.or(0) * 10 + a.not() * 100 + z.not() * 1000;
    bool t = true;
    bool f = false;
    outputBuffer[11] = (t.and(f) ? 1 : 0) + (t.or(f) ? 2 : 0) + (t.not() ? 4 : 0) + (f.not() ? 8 : 0);
    float x = 2.5;
    float y = 0.75;
    outputBuffer[12] = int(x.mul(y).add(x.div(0.5)) * 100);
    outputBuffer[13] = int(x.scale(4.0) + x.mod(1.0) * 10);
    uint big = 4000000000u;
    outputBuffer[14] = big.toInt();
    outputBuffer[15] = int(u.toUInt()) + a.toInt() + int(x.toFloat() * 2);
}
