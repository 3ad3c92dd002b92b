// Slang's if-let on `as` (user guide, "`is` and `as` Operator" and "if-let syntax"): `if (let t = v as T)`
// binds t, of type T, inside the branch when v's concrete type is T; chained over three conformances picked
// at run time from buffer data, with an else branch for the fourth.
//TEST_INPUT:ubuffer(data=[2 0 3 1 1 2], stride=4):name=kinds
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> kinds;
RWStructuredBuffer<int> outputBuffer;

interface IAnimal { int legs(); };
struct Bird : IAnimal { int wings; int legs() { return 2; } };
struct Dog : IAnimal { float speed; int legs() { return 4; } };
struct Ant : IAnimal { uint2 size; int legs() { return 6; } };
struct Snake : IAnimal { int length; int legs() { return 0; } };

IAnimal make(int k, int i) {
    if (k == 0) { Bird b; b.wings = i; return b; }
    if (k == 1) { Dog d; d.speed = float(i) * 1.5; return d; }
    if (k == 2) { Ant a; a.size = uint2(i, i + 1); return a; }
    Snake s;
    s.length = 10 * i;
    return s;
}

int describe(IAnimal a) {
    if (let b = a as Bird)
        return 1000 + b.wings * 10 + b.legs();
    else if (let d = a as Dog) {
        int fast = int(d.speed * 2.0);
        return 2000 + fast;
    } else if (let t = a as Ant)
        return 3000 + int(t.size.x * t.size.y);
    return -a.legs() - 1;
}

[numthreads(6, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int i = int(dispatchThreadID.x);
    outputBuffer[i] = describe(make(kinds[i], i + 1));
}
