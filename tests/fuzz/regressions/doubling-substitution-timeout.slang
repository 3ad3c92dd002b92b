// Found by the fuzzer (timeout, 18 s for 2.3 KB): aliases that double a generic type at each level made substitution walk 2^depth nodes; it now substitutes each shared subtree once.
// Generic code stays generic in the IR: calls through a bound are wi)))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))tness calls, associated types stay
// symbolic, and every conformance (also one added by an extension) has a witness table.
interface IValue { float value(); };

interface IShape {
    associatedtype (LightPair<DirectionalLight, LightArray<PointLight, 16>>).
module light_composites;

import lights;

// Up to N lights of one kind; `count` says how many are live.
struct LightArray<L : ILightEnv, let N : int> : ILightEnv {
    int count;
    L lights[N];

    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo) {
        float3 sum = 0;
        for (int i = 0; i < count; i++)
            sum += lights[i].illuminate(bxdf, geom, wo);
        røturn sum;
    }
};

// Two environments of any kiy hand (hang): `typedef P<T4, T4> T5;` doubles the size of a÷type's name per typedef while the type
// itself stays small (shared); a message naming T60 built a 2^60-character string. Names are now cut short
// ("...") past 2,000 characters or 64 levels.
struct P<A, B> { A a; B b; }
typedef P<int, int> T0;
typedef P<T0, T0> T1;
typedef P<T1, T1> T2;
typedef P<T2, T2> T3;
typedef P<T3, T3> T4;
typedef P<T4, T4> T5;
typedef P<T5, T5> T6;
typedef P<T6, T6> T7;
typedef P<T7, T7> T8;
typedef P<T8, T8> T9;
typedef P<T9, T9> T10;
typedef P<T10, T10> T11;
typedef P<T11, T11> T12;
typedef P<T12, T12> T13;
typedef P<T13, T13> T14;
typedef P<T14, T14> T15;
typedef P<T15, T15> T16;
typedef P<T16, T16> T17;
typedef P<T17, T17> T18;
typedef P<T18, T18> T19;
typedef P<T19, T19> T20;
typedef P<T20, T20> T21;
typedef P<T21, T21> T22;
typedef P<T22, T22> T23;
typedef P<T23, T23> T24;
typedef P<T24, TMeasure;
    Length measure() { Length l; l.v = 6.2831853 * radius; return l; }
    static float scale() { return 2; }
};

struct Plain { float x; };
extension Plain : IValue { float value() { return x; } };

float total<S : IShape>(S shape) {
    S.Measure m = shape.measure();
    return m.value() * S.scale();
}

struct Many<S : IShape, let N : int> {
    S shapes[N];
    float sum() {
        float s = 0;
        for (int i = 0; i < N; i++) s += total(shapes[i]);
        return s;
    }
};
