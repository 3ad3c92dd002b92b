// __init constructors: several overloads, called as Type(args), and a constructor calling a method.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Fraction {
    int num;
    int den;
    __init(int whole) { num = whole; den = 1; }
    __init(int n, int d) {
        num = n;
        den = d;
        reduce();
    }
    [mutating] void reduce() {
        int a = num, b = den;
        while (b != 0) { int t = a % b; a = b; b = t; }
        num /= a;
        den /= a;
    }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Fraction a = Fraction(6);
    Fraction b = Fraction(12, 18);
    Fraction c = Fraction(35, 14);
    outputBuffer[0] = a.num; outputBuffer[1] = a.den;
    outputBuffer[2] = b.num; outputBuffer[3] = b.den;
    outputBuffer[4] = c.num; outputBuffer[5] = c.den;
}
