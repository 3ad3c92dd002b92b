// Globals of a type without data (a struct of methods only), plain and as the concrete type of an
// interface-typed global: nothing to bind, the methods still run (once an internal error, E0999).
//TEST_INPUT: globalSpecializationArg Tripler
//TEST_INPUT:uniform(data=[5]):name=gBase
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IScale {
    int apply(int x);
};

struct Tripler : IScale {
    int apply(int x) { return x * 3; }
};

struct Constants {
    int seven() { return 7; }
};

Constants gConstants;
IScale gScale;
uniform int gBase;

[numthreads(1, 1, 1)]
void computeMain() {
    outputBuffer[0] = gConstants.seven();
    outputBuffer[1] = gScale.apply(gBase);
    outputBuffer[2] = gScale.apply(gConstants.seven()) + gBase;
}
