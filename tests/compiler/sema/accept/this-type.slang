// `This`: in an interface, the type that conforms (factory methods, binary operations on two values of the
// same type); in a struct, `this` and its methods returning copies of itself.
interface IVectorSpace {
    This add(This other);
    This scale(float s);
    static This zero();
};

struct Spectrum : IVectorSpace {
    float4 samples;
    Spectrum add(Spectrum other) {
        Spectrum r;
        r.samples = samples + other.samples;
        return r;
    }
    Spectrum scale(float s) {
        Spectrum r = this;
        r.samples *= s;
        return r;
    }
    static Spectrum zero() {
        Spectrum r;
        r.samples = 0;
        return r;
    }
};

struct Rgb : IVectorSpace {
    float3 c;
    Rgb add(Rgb other) {
        Rgb r;
        r.c = this.c + other.c;
        return r;
    }
    Rgb scale(float s) {
        Rgb r;
        r.c = c * s;
        return r;
    }
    static Rgb zero() {
        Rgb r;
        r.c = 0;
        return r;
    }
};

// Generic code that only knows `This`: a weighted average of any vector space.
T weightedAverage<T : IVectorSpace>(T a, T b, float wa, float wb) {
    T sum = T.zero();
    sum = sum.add(a.scale(wa));
    sum = sum.add(b.scale(wb));
    return sum.scale(1.0 / (wa + wb));
}

float4 use(Spectrum s0, Spectrum s1, Rgb r0, Rgb r1) {
    Spectrum s = weightedAverage(s0, s1, 1, 3);
    Rgb r = weightedAverage(r0, r1, 0.5, 0.5);
    return s.samples + float4(r.c, 1);
}
