// A type that holds a resource cannot be stored in an interface-typed value (Slang's rule for dynamic
// dispatch: the payload is plain bits).
interface ISource { float read(int i); };
struct FromBuffer : ISource {
    StructuredBuffer<float> data;
    float read(int i) { return data[i]; }
};
StructuredBuffer<float> gData;

float first() {
    FromBuffer b;
    b.data = gData;
    ISource s = b;
    return s.read(0);
}
