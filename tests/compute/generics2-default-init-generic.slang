// `T()` and `T t;` with T : IDefaultInitializable run the default initializer of the type T is specialized
// with: a struct's `__init()`, its field default values (also of a generic struct), and zero for builtin
// scalars and vectors.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct WithInit : IDefaultInitializable {
    int x = 5;
    __init() { x = 9; }
}
struct WithDefaults : IDefaultInitializable {
    int a = 4;
    int b = 7;
}
struct Sized<let N : int> : IDefaultInitializable {
    int v = N * 2;
}
struct Outer : IDefaultInitializable {
    WithInit inner;
    int k = 3;
}

T make<T : IDefaultInitializable>() { return T(); }
T declared<T : IDefaultInitializable>() {
    T t;
    return t;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = make<WithInit>().x;
    outputBuffer[1] = declared<WithInit>().x;
    outputBuffer[2] = make<int>() + 1;
    outputBuffer[3] = declared<WithDefaults>().a * 10 + make<WithDefaults>().b;
    outputBuffer[4] = int(make<float3>().z) + 2;
    outputBuffer[5] = declared<Sized<3> >().v;
    Outer o = declared<Outer>();
    outputBuffer[6] = o.inner.x * 10 + o.k;
    outputBuffer[7] = int(declared<uint2>().y) + 8;
}
