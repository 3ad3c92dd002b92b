// Typed byte-address access: Load<T> and Store<T> of a struct (a nested struct, an array, vectors), of scalars,
// and Store(offset, value) with T inferred from a non-uint value; words at Slang's natural layout; a store
// whose offset and value have side effects.
//TEST_INPUT:ubuffer(data=[7 1069547520 1075838976 11 12 1082130432 1084227584 1086324736 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=buffer
RWByteAddressBuffer buffer;

struct Inner {
    float2 c;
    uint d[2];
};

struct Record {
    int a;
    Inner inner;
    float3 v;
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint base = dispatchThreadID.x * 4;
    Record r = buffer.Load<Record>(base);
    r.a += 100;
    r.inner.d[1] = r.inner.d[0] + r.inner.d[1];
    buffer.Store<Record>(base + 32, r);
    float half = buffer.Load<float>(base + 4) * 0.5;
    buffer.Store(base + 64, half);
    buffer.Store(base + 68, int2(-1, int(r.v.z)));
    buffer.Store(base + 76, buffer.Load<uint2>(base + 12).yx);
    buffer.Store<int>(base + 84, r.a * 2);
    buffer.Store(base + 88, uint(r.inner.c.y));
    // A typed store's offset and value are each evaluated once (they are stored in locals first).
    uint n = 1;
    buffer.Store<uint2>(base + 96 + 4 * (n++ - 1), uint2(n, 7));
}
