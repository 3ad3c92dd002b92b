// Free operator overloads on a struct, with mixed operand types (S * float, float * S).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Complex {
    int re;
    int im;
    __init(int r, int i) { re = r; im = i; }
};

Complex operator+(Complex a, Complex b) { return Complex(a.re + b.re, a.im + b.im); }
Complex operator-(Complex a, Complex b) { return Complex(a.re - b.re, a.im - b.im); }
Complex operator*(Complex a, Complex b) { return Complex(a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re); }
Complex operator*(Complex a, int s) { return Complex(a.re * s, a.im * s); }
Complex operator*(int s, Complex a) { return Complex(a.re * s * 10, a.im * s * 10); }
int operator%(Complex a, int m) { return (a.re + a.im) % m; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Complex a = Complex(1, 2);
    Complex b = Complex(3, -4);
    Complex c = a + b * a - Complex(1, 1);
    outputBuffer[0] = c.re;
    outputBuffer[1] = c.im;
    Complex d = a * 3;
    Complex e = 2 * a;
    outputBuffer[2] = d.re * 100 + d.im;
    outputBuffer[3] = e.re * 100 + e.im;
    outputBuffer[4] = (a + a + a + a) % 5;
    outputBuffer[5] = 7 * 6 + 1;  // builtin operators are untouched
}
