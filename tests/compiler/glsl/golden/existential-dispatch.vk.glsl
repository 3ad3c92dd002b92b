#version 450
layout(local_size_x = 4, local_size_y = 1, local_size_z = 1) in;

struct Int {
    int v;
};

struct Pair {
    float a;
    bool b;
};

struct One {
    int empty;
};
layout(std430, set = 0, binding = 1) buffer outputBuffer_Buffer {
    int data[];
} outputBuffer;

int facet_srem(int a, int b) { return sign(a) * (abs(a) % abs(b)); }

uint[3] v_pack_IValue_One(One value)
{
    return uint[3](0u, 0u, 0u);
}

uint[3] v_pack_IValue_Int(Int value)
{
    return uint[3](1u, uint(value.v), 0u);
}

uint[3] v_pack_IValue_Pair(Pair value)
{
    return uint[3](2u, floatBitsToUint(value.a), uint(value.b));
}

uint[3] make(int k)
{
    if (k == 0) {
        return v_pack_IValue_One(One(0));
    }
    if (k == 1) {
        Int i;
        i.v = 5;
        return v_pack_IValue_Int(i);
    }
    Pair p;
    p.a = 2.0;
    p.b = true;
    return v_pack_IValue_Pair(p);
}

One v_unpack_IValue_One(uint[3] boxed)
{
    return One(0);
}

void One_add(inout One self, int n)
{
}

Int v_unpack_IValue_Int(uint[3] boxed)
{
    return Int(int(boxed[1u]));
}

void Int_add(inout Int self, int n)
{
    self.v += n;
}

Pair v_unpack_IValue_Pair(uint[3] boxed)
{
    return Pair(uintBitsToFloat(boxed[1u]), boxed[2u] != 0u);
}

void Pair_add(inout Pair self, int n)
{
    self.a += float(n);
}

void v_dispatch_IValue_add(inout uint[3] self, int a1)
{
    switch (int(self[0u])) {
        case 0:
            {
                One value = v_unpack_IValue_One(self);
                One_add(value, a1);
                self = v_pack_IValue_One(value);
                return;
            }
        case 1:
            {
                Int value_1 = v_unpack_IValue_Int(self);
                Int_add(value_1, a1);
                self = v_pack_IValue_Int(value_1);
                return;
            }
        case 2:
            {
                Pair value_2 = v_unpack_IValue_Pair(self);
                Pair_add(value_2, a1);
                self = v_pack_IValue_Pair(value_2);
                return;
            }
    }
    return;
}

int One_get(One self)
{
    return 1;
}

int Int_get(Int self)
{
    return self.v;
}

int Pair_get(Pair self)
{
    return self.b ? int(self.a) : 0;
}

int v_dispatch_IValue_get(uint[3] self)
{
    switch (int(self[0u])) {
        case 0:
            {
                One value = v_unpack_IValue_One(self);
                int result = One_get(value);
                return result;
            }
        case 1:
            {
                Int value_1 = v_unpack_IValue_Int(self);
                int result_1 = Int_get(value_1);
                return result_1;
            }
        case 2:
            {
                Pair value_2 = v_unpack_IValue_Pair(self);
                int result_2 = Pair_get(value_2);
                return result_2;
            }
    }
    return 0;
}

void computeMain(uvec3 id)
{
    uint[3] v = make(facet_srem(int(id.x), 3));
    v_dispatch_IValue_add(v, 2);
    outputBuffer.data[id.x] = v_dispatch_IValue_get(v) + ((v[0u] == 2u) ? 100 : 0);
}

void main()
{
    uvec3 id = gl_GlobalInvocationID;
    computeMain(id);
}
