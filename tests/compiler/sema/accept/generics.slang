// Generic functions and structs: `T f<T : IFoo>(T x)`, the `__generic` prefix form, where clauses, several
// parameters, explicit and inferred arguments, generic structs with methods, nested generic applications.
interface IBlendable {
    This blend(This other, float t);
    float weight();
};

struct Radiance : IBlendable {
    float3 rgb;
    Radiance blend(Radiance other, float t) {
        Radiance r;
        r.rgb = lerp(rgb, other.rgb, t);
        return r;
    }
    float weight() { return dot(rgb, float3(0.2126, 0.7152, 0.0722)); }
};

struct Coverage : IBlendable {
    float alpha;
    Coverage blend(Coverage other, float t) {
        Coverage c;
        c.alpha = lerp(alpha, other.alpha, t);
        return c;
    }
    float weight() { return alpha; }
};

T mix<T : IBlendable>(T a, T b, float t) { return a.blend(b, t); }

__generic<T : IBlendable>
T heavier(T a, T b) { return a.weight() >= b.weight() ? a : b; }

float totalWeight<A, B>(A a, B b) where A : IBlendable where B : IBlendable { return a.weight() + b.weight(); }

// A generic struct: a history of N frames of any blendable value.
struct Accumulator<T : IBlendable> {
    T current;
    float frames;

    [mutating]
    void add(T sample) {
        frames += 1;
        current = current.blend(sample, 1.0 / frames);
    }
    T get() { return current; }
};

struct Pair<A, B> {
    A first;
    B second;
};

Pair<B, A> swap<A, B>(Pair<A, B> p) {
    Pair<B, A> q;
    q.first = p.second;
    q.second = p.first;
    return q;
}

float use(Radiance r0, Radiance r1, Coverage c0, Coverage c1) {
    Radiance r = mix(r0, r1, 0.5);                 // inferred
    Coverage c = mix<Coverage>(c0, c1, 0.25);      // explicit
    Radiance h = heavier(r, r1);
    Accumulator<Radiance> acc;
    acc.current = r0;
    acc.frames = 1;
    acc.add(r1);
    Pair<Radiance, Coverage> p;
    p.first = acc.get();
    p.second = c;
    Pair<Coverage, Radiance> q = swap(p);
    Pair<Pair<float, int>, float3> nested;
    nested.first.second = 2;
    return totalWeight(h, q.first) + totalWeight<Radiance, Coverage>(q.second, c1) + nested.first.second;
}
