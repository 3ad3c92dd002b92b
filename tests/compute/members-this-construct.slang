// `This` as a constructor (`This(args)` calls an `__init`), as a parameter and result type of static and
// instance methods, and inside an extension, where it is the extended type.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Fraction {
    int num;
    int den;
    __init(int n, int d) { num = n; den = d; }
    static This half() { return This(1, 2); }
    This times(This other) { return This(num * other.num, den * other.den); }
};

extension Fraction {
    This inverted() { return This(den, num); }
    static int denominatorOf(This f) { return f.den; }
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Fraction a = Fraction.half();
    Fraction b = Fraction(3, 4);
    Fraction c = a.times(b);
    outputBuffer[0] = c.num * 100 + c.den;
    Fraction d = c.inverted();
    outputBuffer[1] = d.num * 100 + d.den;
    outputBuffer[2] = Fraction.denominatorOf(b.times(b));
    outputBuffer[3] = a.times(a).inverted().num;
}
