// `extension IFoo : IBar`: every IFoo must now be an IBar; each type supplies it in its own extension, and
// generic code bounded only by IFoo can call IBar's requirement.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface ILight { int power(); };
interface ICaster { int bias(); };

struct Lamp : ILight { int watts; int power() { return watts; } };
struct Sun : ILight { int power() { return 1000; } };

extension ILight : ICaster {}
extension Lamp : ICaster { int bias() { return 2; } };
extension Sun : ICaster { int bias() { return 5; } };

int shadowed<L : ILight>(L light) { return light.power() - light.bias(); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Lamp lamp = { 60 };
    Sun sun;
    outputBuffer[0] = shadowed(lamp);
    outputBuffer[1] = shadowed(sun);
    outputBuffer[2] = lamp.bias() * sun.bias();
}
