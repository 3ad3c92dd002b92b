// `type_param T : I;` declares a global generic type parameter: globalSpecializationArg gives its type, and
// code uses T through its bound (static methods, static constants, values of type T, generic structs of T).
//TEST_INPUT: globalSpecializationArg Cube
//TEST_INPUT: globalSpecializationArg Triple
//TEST_INPUT:ubuffer(data=[2 3 4 5], stride=4):name=inputBuffer
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
StructuredBuffer<int> inputBuffer;
RWStructuredBuffer<int> outputBuffer;

interface IPower {
    static int raise(int x);
    static const int degree;
}
struct Square : IPower {
    static int raise(int x) { return x * x; }
    static const int degree = 2;
}
struct Cube : IPower {
    static int raise(int x) { return x * x * x; }
    static const int degree = 3;
}

interface IScale {
    int scale(int x);
}
struct Triple : IScale {
    int scale(int x) { return 3 * x; }
}

type_param P : IPower;
type_param S : IScale;

struct Pair<T : IPower> {
    int a;
    int sum() { return T.raise(a) + T.degree; }
}

int apply<U : IScale>(U u, int x) { return u.scale(x); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = P.raise(inputBuffer[0]);
    outputBuffer[1] = P.degree;
    Pair<P> pair;
    pair.a = inputBuffer[1];
    outputBuffer[2] = pair.sum();
    S s;
    outputBuffer[3] = s.scale(inputBuffer[2]);
    outputBuffer[4] = apply(s, inputBuffer[3]);
    outputBuffer[5] = P.raise(s.scale(1));
}
